#include "frictune/tune/objective.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "frictune/validation.h"

#include "../optimize/worker_team.h"

namespace frictune {
namespace {

// The run's convergence time, or its duration when it never settles.
double SettlingOrDuration(const ScenarioOutcome& outcome, const TuneScenario& scenario) {
  return outcome.metrics.convergence_time.value_or(scenario.config.scenario.duration);
}

struct Requirement {
  const char* name;
  const char* unit;
  std::optional<double> limit;
  double (*value)(const ScenarioOutcome&, const TuneScenario&);
};

std::vector<Requirement> RequirementsOf(const Requirements& r) {
  return {
      {"convergence_time", "s", r.convergence_time, &SettlingOrDuration},
      {"max_abs_current", "A", r.max_abs_current,
       [](const ScenarioOutcome& o, const TuneScenario&) { return o.metrics.max_abs_current; }},
      {"chattering", "A/s", r.chattering,
       [](const ScenarioOutcome& o, const TuneScenario&) { return o.metrics.chattering; }},
  };
}

void ReadNumber(const nlohmann::json& json, const std::string& where, double* target) {
  if (!json.is_number()) {
    throw std::invalid_argument(where + " must be a number, while " + json.dump() + " was given");
  }
  *target = json.get<double>();
}

}  // namespace

void ObjectiveSettings::Validate() const {
  RequireAtLeast("weights.convergence_time", weights.convergence_time, 0.0);
  RequireAtLeast("weights.itae", weights.itae, 0.0);
  RequireAtLeast("weights.chattering", weights.chattering, 0.0);
  RequireAtLeast("weights.saturation", weights.saturation, 0.0);
  RequireAtLeast("weights.convergence_target", weights.convergence_target, 0.0);
  RequireAbove("requirements.penalty", requirements.penalty, 0.0);
  for (const Requirement& r : RequirementsOf(requirements)) {
    if (r.limit) RequireAbove(std::string("requirements.") + r.name, *r.limit, 0.0);
  }
  if (combine != "worst" && combine != "mean") {
    throw std::invalid_argument("combine must be worst or mean, while '" + combine +
                                "' was given");
  }
  RequireAbove("divergence_error", divergence_error, 0.0);
  RequireAbove("failure_cost", failure_cost, 0.0);
  RequireFinite("failure_cost", failure_cost);
}

void ApplyObjectiveJson(const nlohmann::json& json, const std::string& source,
                        ObjectiveSettings* settings) {
  if (!json.is_object()) throw std::invalid_argument(source + ": expected a JSON object");
  ObjectiveWeights& w = settings->weights;
  Requirements& r = settings->requirements;
  for (const auto& [key, value] : json.items()) {
    const std::string where = source + ": " + key;
    if (key == "combine") {
      if (!value.is_string()) throw std::invalid_argument(where + " must be worst or mean");
      settings->combine = value.get<std::string>();
    } else if (key == "divergence_error") {
      ReadNumber(value, where, &settings->divergence_error);
    } else if (key == "failure_cost") {
      ReadNumber(value, where, &settings->failure_cost);
    } else if (key == "weights" && value.is_object()) {
      for (const auto& [name, weight] : value.items()) {
        double* target = name == "convergence_time" ? &w.convergence_time
                         : name == "itae"           ? &w.itae
                         : name == "chattering"     ? &w.chattering
                         : name == "saturation"     ? &w.saturation
                         : name == "convergence_target" ? &w.convergence_target
                                                    : nullptr;
        if (!target) {
          throw std::invalid_argument(where + "." + name +
                                      " is unknown (convergence_time, itae, chattering, "
                                      "saturation, convergence_target)");
        }
        ReadNumber(weight, where + "." + name, target);
      }
    } else if (key == "requirements" && value.is_object()) {
      for (const auto& [name, limit] : value.items()) {
        if (name == "penalty") {
          ReadNumber(limit, where + ".penalty", &r.penalty);
          continue;
        }
        std::optional<double>* target = name == "convergence_time" ? &r.convergence_time
                                        : name == "max_abs_current" ? &r.max_abs_current
                                        : name == "chattering"      ? &r.chattering
                                                                    : nullptr;
        if (!target) {
          throw std::invalid_argument(
              where + "." + name +
              " is unknown (convergence_time, max_abs_current, chattering, penalty)");
        }
        double number = 0.0;
        ReadNumber(limit, where + "." + name, &number);
        *target = number;
      }
    } else if (key != "scenarios" && key != "about") {
      throw std::invalid_argument(where + " is unknown (combine, weights, requirements, "
                                          "divergence_error, failure_cost, scenarios)");
    }
  }
  try {
    settings->Validate();
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": " + error.what());
  }
}

TuningObjective::TuningObjective(std::vector<TuneScenario> scenarios,
                                 std::vector<TunedVariable> variables, ObjectiveSettings settings)
    : scenarios_(std::move(scenarios)), variables_(std::move(variables)),
      settings_(std::move(settings)) {
  settings_.Validate();
  if (scenarios_.empty()) throw std::invalid_argument("a tune needs at least one scenario");
  if (variables_.empty()) throw std::invalid_argument("a tune needs at least one variable");
  for (const TunedVariable& v : variables_) v.Validate();
  // Everything but the controller is fixed by the scenario: check it now, so that a
  // candidate's failure can only be the candidate's.
  for (const TuneScenario& s : scenarios_) {
    try {
      const Manipulator plant = MakePlant(s.config);
      MakeNominalModel(s.config);
      const Disturbance disturbance(s.config.disturbance, s.config.scenario.seed);
      Simulator(plant, disturbance, s.config.reference, s.config.control);
      Encoder(s.config.sensor, s.config.control.sample_time, 1);
      MetricsAccumulator{s.config.metrics};
      RequireAbove("scenario.duration", s.config.scenario.duration, 0.0);
      ReadVariables(variables_, s.config);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("scenario '" + s.name + "': " + error.what());
    }
  }
}

ScenarioOutcome TuningObjective::Run(const TuneScenario& scenario,
                                     const std::vector<double>& values) const {
  ScenarioOutcome outcome;
  SimulationConfig config = scenario.config;
  WriteVariables(variables_, values, &config);
  const double limit = config.control.current_limit;
  MetricsAccumulator metrics(config.metrics);
  long saturated = 0;
  try {
    SimulateStream(config, [&](const TrajectorySample& sample) {
      if (!(std::abs(sample.error) <= settings_.divergence_error)) {
        std::ostringstream reason;
        reason << "diverged: |e| = " << std::abs(sample.error) << " rad at t = " << sample.time
               << " s";
        outcome.failure = reason.str();
        return false;
      }
      metrics.Add(sample);
      // The drive clamps exactly to the limit, so equality means saturated.
      if (std::abs(sample.current) >= limit) ++saturated;
      return true;
    });
  } catch (const std::invalid_argument& error) {
    outcome.failure = std::string("rejected: ") + error.what();
  }
  if (outcome.failure.empty() && metrics.Samples() >= 2) {
    outcome.metrics = metrics.Result();
    outcome.saturation = static_cast<double>(saturated) / metrics.Samples();
    const ObjectiveWeights& w = settings_.weights;
    outcome.cost = w.convergence_time * SettlingOrDuration(outcome, scenario) +
                   w.itae * outcome.metrics.itae + w.chattering * outcome.metrics.chattering +
                   w.saturation * outcome.saturation;
    if (scenario.target_convergence_time) {
      outcome.cost += w.convergence_target *
                      std::abs(SettlingOrDuration(outcome, scenario) - *scenario.target_convergence_time);
    }
    for (const Requirement& r : RequirementsOf(settings_.requirements)) {
      if (!r.limit) continue;
      const double value = r.value(outcome, scenario);
      if (!(value <= *r.limit)) {
        outcome.violated.push_back(r.name);
        outcome.cost += settings_.requirements.penalty * (1.0 + (value - *r.limit) / *r.limit);
      }
    }
    if (!std::isfinite(outcome.cost)) outcome.failure = "the cost is not finite";
  } else if (outcome.failure.empty()) {
    outcome.failure = "diverged at the first sample";
  }
  if (!outcome.failure.empty()) {
    if (metrics.Samples() >= 2) outcome.metrics = metrics.Result();
    outcome.failed = true;
    outcome.cost = settings_.failure_cost;
    outcome.violated.clear();
    for (const Requirement& r : RequirementsOf(settings_.requirements)) {
      if (r.limit) outcome.violated.push_back(r.name);
    }
  }
  return outcome;
}

Evaluation TuningObjective::Evaluate(const std::vector<double>& values, int threads) const {
  if (values.size() != variables_.size()) {
    throw std::invalid_argument("the objective takes " + std::to_string(variables_.size()) +
                                " values, while " + std::to_string(values.size()) +
                                " were given");
  }
  const int n = static_cast<int>(scenarios_.size());
  Evaluation evaluation;
  evaluation.scenarios.resize(n);
  // Scenarios on sleeping worker threads (internal::WorkerTeam), each taking the next.
  internal::RunEach(threads, n, [&](int i) { evaluation.scenarios[i] = Run(scenarios_[i], values); });
  double worst = 0.0, sum = 0.0, weights = 0.0;
  for (int i = 0; i < n; ++i) {
    const double weighted = scenarios_[i].weight * evaluation.scenarios[i].cost;
    worst = std::max(worst, weighted);
    sum += weighted;
    weights += scenarios_[i].weight;
  }
  evaluation.objective = settings_.combine == "worst" ? worst : sum / weights;
  return evaluation;
}

std::vector<std::string> TuningObjective::UnmetRequirements(const Evaluation& evaluation) const {
  std::vector<std::string> unmet;
  for (const Requirement& r : RequirementsOf(settings_.requirements)) {
    if (!r.limit) continue;
    double worst = -HUGE_VAL;
    std::size_t where = 0;
    for (std::size_t i = 0; i < scenarios_.size(); ++i) {
      const double value = r.value(evaluation.scenarios[i], scenarios_[i]);
      if (!(value <= worst)) {
        worst = value;
        where = i;
      }
    }
    if (worst <= *r.limit) continue;
    std::ostringstream text;
    text << r.name << " <= " << *r.limit << " " << r.unit << " (worst " << worst << " " << r.unit
         << ", '" << scenarios_[where].name << "'"
         << (evaluation.scenarios[where].failed ? ", " + evaluation.scenarios[where].failure : "")
         << ")";
    unmet.push_back(text.str());
  }
  return unmet;
}

}  // namespace frictune
