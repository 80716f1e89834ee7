#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/model_json.h"
#include "frictune/report/output_file.h"
#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"
#include "frictune/sim/trajectory.h"
#include "frictune/tune/objective.h"
#include "frictune/tune/scenario.h"
#include "frictune/tune/scenario_file.h"
#include "frictune/tune/tuner.h"
#include "frictune/tune/variables.h"

namespace frictune::cli {
namespace {

struct TuneOptions {
  std::string config_path;
  std::string controller;  // empty: the configuration's controller.kind
  std::string scenarios_path;
  std::string variables;   // empty: the controller's defaults
  std::string combine;     // empty: the scenario file's or "worst"
  std::vector<std::string> requirements;
  double duration = 4.0;
  TunerOptions tuner;
  std::string json_path;
  std::string report_path;
  std::string output_path;
};

// "section.key=value" for each setting a scenario changes, as simulate --set takes them.
std::vector<std::string> SetArguments(const nlohmann::json& overrides) {
  std::vector<std::string> arguments;
  for (const auto& [section, keys] : overrides.items()) {
    for (const auto& [key, value] : keys.items()) {
      arguments.push_back(section + "." + key + "=" +
                          (value.is_string() ? value.get<std::string>() : value.dump()));
    }
  }
  return arguments;
}

void ApplyRequirement(const std::string& text, ObjectiveSettings* settings) {
  const std::size_t equals = text.find('=');
  const nlohmann::json limit = equals == std::string::npos
                                   ? nlohmann::json()
                                   : nlohmann::json::parse(text.substr(equals + 1), nullptr, false);
  if (!limit.is_number()) throw std::invalid_argument("'" + text + "' must be NAME=NUMBER");
  ApplyObjectiveJson({{"requirements", {{text.substr(0, equals), limit}}}}, "'" + text + "'",
                     settings);
}

struct Setup {
  SimulationConfig base;
  std::vector<TunedVariable> variables;
  std::unique_ptr<TuningObjective> objective;
};

Setup Prepare(const TuneOptions& options) {
  Setup setup;
  if (!options.config_path.empty()) {
    ApplyConfigJson(ReadJsonFile(options.config_path), options.config_path, &setup.base);
  }
  if (!options.controller.empty()) setup.base.controller = options.controller;
  setup.variables = options.variables.empty()
                        ? DefaultVariables(setup.base.controller)
                        : ParseVariables(options.variables, setup.base.controller);
  ObjectiveSettings settings;
  std::vector<TuneScenario> scenarios;
  if (options.scenarios_path.empty()) {
    scenarios = ScenariosFromJson(DefaultScenariosJson(options.duration), "default scenarios",
                                  setup.base);
  } else {
    ScenarioFile file =
        ScenarioFileFromJson(ReadJsonFile(options.scenarios_path), options.scenarios_path, setup.base);
    settings = file.settings;
    scenarios = std::move(file.scenarios);
  }
  if (!options.combine.empty()) settings.combine = options.combine;
  for (const std::string& requirement : options.requirements) {
    ApplyRequirement(requirement, &settings);
  }
  setup.objective = std::make_unique<TuningObjective>(std::move(scenarios), setup.variables, settings);
  return setup;
}

// A scenario's outcome for one set of gains, with the response those gains give
// ("trajectory", the simulate JSON's columns) simulated again with them written into the
// scenario, since the objective's runs keep none; null for a run that fails (the starting
// gains may diverge).
nlohmann::json OutcomeJson(const TuneScenario& scenario, const std::vector<TunedVariable>& variables,
                           const std::vector<double>& values, const ScenarioOutcome& outcome) {
  SimulationConfig config = scenario.config;
  WriteVariables(variables, values, &config);
  nlohmann::json trajectory = nullptr;
  try {
    trajectory = TrajectoryToJson(Simulate(config).trajectory);
  } catch (const std::exception&) {
    // A rejected or diverging candidate: no response to draw.
  }
  return {{"metrics", MetricsToJson(outcome.metrics)},
          {"saturation", outcome.saturation},
          {"cost", outcome.cost},
          {"failed", outcome.failed ? nlohmann::json(outcome.failure) : nullptr},
          {"requirements_violated", outcome.violated},
          {"trajectory", trajectory}};
}

nlohmann::json GainsJson(const std::vector<TunedVariable>& variables,
                         const std::vector<double>& values) {
  nlohmann::json gains = nlohmann::json::object();
  for (std::size_t i = 0; i < variables.size(); ++i) gains[variables[i].name] = values[i];
  return gains;
}

// The contract's keys and what the tune page draws (docs/report.md), so that
// 'frictune report' renders the same page from the file later.
nlohmann::json ResultJson(const TuneOptions& options, const Setup& setup, const TuneResult& r) {
  nlohmann::json variables = nlohmann::json::array();
  for (const TunedVariable& v : setup.variables) {
    variables.push_back({{"name", v.name}, {"key", v.key}, {"lower", v.lower},
                         {"upper", v.upper}, {"log", v.log}});
  }
  nlohmann::json scenarios = nlohmann::json::array();
  const std::vector<TuneScenario>& list = setup.objective->scenarios();
  for (std::size_t i = 0; i < list.size(); ++i) {
    scenarios.push_back(
        {{"name", list[i].name},
         {"weight", list[i].weight},
         {"set", SetArguments(list[i].overrides)},
         {"before", OutcomeJson(list[i], setup.variables, r.start, r.before.scenarios[i])},
         {"after", OutcomeJson(list[i], setup.variables, r.tuned, r.after.scenarios[i])}});
  }
  return {{"controller", setup.base.controller},
          {"optimizer", options.tuner.optimizer},
          {"budget", options.tuner.budget},
          {"seed", options.tuner.seed},
          {"combine", setup.objective->settings().combine},
          {"variables", variables},
          {"gains_before", GainsJson(setup.variables, r.start)},
          {"gains", GainsJson(setup.variables, r.tuned)},
          {"objective_before", r.before.objective},
          {"objective_after", r.after.objective},
          {"objective_history", r.objective_history},
          {"evaluations", r.evaluations},
          {"seconds", r.seconds},
          {"termination", r.termination},
          {"unmet_requirements", r.unmet},
          {"scenarios", scenarios}};
}

std::string Cell(const ScenarioOutcome& o) {
  if (o.failed) return "failed (" + o.failure + ")";
  const Metrics& m = o.metrics;
  std::string text = (m.convergence_time ? Format("%6.3f s", *m.convergence_time) : " never  ") +
                     Format(" %8.5f", m.iae) + Format(" %8.5f", m.itae) +
                     Format(" %5.2f A", m.max_abs_current) + Format(" %8.3f", m.chattering);
  return text + "  " + (o.violated.empty() ? "met" : "not met: " + JoinText(o.violated, ","));
}

void PrintResult(const Setup& setup, const TuneResult& r) {
  std::cout << "tuned " << setup.base.controller << " over "
            << setup.objective->scenarios().size() << " scenarios ("
            << setup.objective->settings().combine << " case), " << r.evaluations
            << " evaluations, " << Format("%.1f s", r.seconds) << "; " << r.termination << '\n';
  std::cout << "  gain            start        tuned\n";
  for (std::size_t i = 0; i < setup.variables.size(); ++i) {
    std::string name = setup.variables[i].name;
    name.resize(std::max<std::size_t>(name.size() + 1, 16), ' ');
    std::cout << "  " << name << Format("%-12.6g", r.start[i]) << " " << Format("%.6g", r.tuned[i]) << '\n';
  }
  std::cout << "  objective       " << Format("%-12.6g", r.before.objective) << " "
            << Format("%.6g", r.after.objective) << "\n\n";
  std::cout << "scenario: before / after  (T_c, IAE [rad*s], ITAE [rad*s^2], max |I|, "
               "chattering [A/s], requirements)\n";
  const std::vector<TuneScenario>& list = setup.objective->scenarios();
  for (std::size_t i = 0; i < list.size(); ++i) {
    std::cout << "  " << list[i].name << '\n'
              << "    before " << Cell(r.before.scenarios[i]) << '\n'
              << "    after  " << Cell(r.after.scenarios[i]) << '\n';
  }
}

int RunTune(TuneOptions options) {
  Progress progress(true);
  options.tuner.progress = [&progress](const std::string& stage, std::int64_t evaluations,
                                       double best) {
    progress.Update(stage + " " + std::to_string(evaluations) + " evaluations  best objective " +
                    Format("%.6g", best));
  };
  const Setup setup = Prepare(options);
  const TuneResult result =
      Tuner(options.tuner).Tune(*setup.objective, ReadVariables(setup.variables, setup.base));
  progress.Update("");
  if (!options.output_path.empty()) {
    SimulationConfig tuned = setup.base;
    WriteVariables(setup.variables, result.tuned, &tuned);
    nlohmann::json config = ConfigToJson(tuned);
    config["about"] = "frictune simulate configuration with the gains frictune tune found (" +
                      options.tuner.optimizer + ", seed " + std::to_string(options.tuner.seed) +
                      "); a scenario of the tune is this with its \"set\" list applied";
    WriteFileAtomically(options.output_path, config.dump(2) + "\n");
  }
  if (!options.json_path.empty() || !options.report_path.empty()) {
    WriteResult("tune",
                options.scenarios_path.empty() ? "default scenarios" : options.scenarios_path,
                ResultJson(options, setup, result), options.json_path, options.report_path);
  }
  PrintResult(setup, result);
  for (const std::string& unmet : result.unmet) {
    std::cerr << "error: requirement cannot be met: " << unmet << '\n';
  }
  return result.unmet.empty() ? 0 : 1;
}

}  // namespace

void AddTuneCommand(CLI::App& app, Runner* runner) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* command = app.add_subcommand(
      "tune",
      "Tune a controller's gains against the closed-loop simulation over several scenarios");
  command->footer(
      "Each candidate runs the closed loop of every scenario (no trajectory kept) and scores\n"
      "per scenario  T_c + 10 ITAE + 0.01 chattering + 2 saturation  (T_c the convergence\n"
      "time, the duration when it never settles; saturation the fraction of samples at the\n"
      "current limit), plus a penalty per requirement not met; the objective is the worst\n"
      "scenario (or the weighted mean). Diverging or rejected candidates get a finite penalty.\n"
      "Default scenarios: payloads 0.5, 1.0, 1.5 kg from the paper's start and from a 30 mrad\n"
      "error; 1.0 kg compensating a fit identified from a noisy sweep; 1.0 kg with a step,\n"
      "sinusoidal and noise disturbance. A scenario file holds {\"scenarios\": [{\"name\",\n"
      "\"weight\", \"set\": {section: {key: value}}, \"identified_compensation\": {},\n"
      "\"target_convergence_time\"}], \"combine\", \"weights\", \"requirements\"}\n"
      "(docs/tuning.md; data/tune_scenarios.json; data/paper_calibration.json).\n"
      "Variables (--variables): anftsm k,k1,k2,gamma,delta (+a1,a2,eta); smc lambda,k,\n"
      "switching_gain,delta; tsm alpha,...; ntsm beta,...; pid kp,ki,kd; or KEY:LO:HI[:log].\n"
      "-o writes a configuration for 'frictune simulate --config'; with a scenario's --set\n"
      "list (in --json) it reproduces that scenario's reported metrics, but for a scenario\n"
      "with an identified compensation, whose fit is made in memory.\n"
      "Exit 1 when a requirement cannot be met (named on stderr).\n"
      "\nExample:\n  frictune tune --controller anftsm --optimizer ga+nlopt:LN_BOBYQA --budget 1200 "
      "--seed 1 --json tune.json -o tuned.json");
  command->add_option("--config", options->config_path,
                      "Base configuration JSON (keys of data/picking_manipulator.json)")
      ->check(CLI::ExistingFile);
  command->add_option("--controller", options->controller, "anftsm | smc | tsm | ntsm | pid")
      ->check(OneOf(ControllerKinds()));
  command->add_option("--scenarios", options->scenarios_path, "Scenario and objective JSON")
      ->check(CLI::ExistingFile);
  command->add_option("--variables", options->variables,
                      "Comma-separated variables (default: the controller's)");
  command->add_option("--optimizer", options->tuner.optimizer,
                      "ga | nlopt:ALG[:LOCAL] | ga+nlopt:ALG[:LOCAL] (NLopt names)")
      ->capture_default_str();
  command
      ->add_option("--budget", options->tuner.budget,
                   "Objective evaluations of the search, never exceeded; the GA's share\n"
                   "(all, or 70 % with ga+nlopt) must hold one generation (--population)")
      ->check(WholeNumber(10, kLargestInt64))
      ->capture_default_str();
  command->add_option("--population", options->tuner.population, "GA population (two islands)")
      ->check(WholeNumber(4, kLargestInt))
      ->capture_default_str();
  command->add_option("--seed", options->tuner.seed, "Seed of the search")
      ->check(WholeNumber(0, kLargestUint64))
      ->capture_default_str();
  command->add_option("--threads", options->tuner.threads, "Worker threads, 0 = all cores")
      ->check(WholeNumber(0, kLargestInt))
      ->capture_default_str();
  command->add_option("--combine", options->combine, "worst | mean over the scenarios")
      ->check(OneOf({"worst", "mean"}));
  command->add_option("--require", options->requirements,
                      "NAME=LIMIT: convergence_time [s], max_abs_current [A], chattering [A/s]")
      ->allow_extra_args(false);
  CLI::Option* duration = command->add_option("--duration", options->duration,
                                               "Duration of each default scenario [s]")
                             ->capture_default_str();
  command->add_option("--json", options->json_path, "Write gains, objectives and metrics as JSON")
      ->check(OutputFile());
  AddReportOption(*command, &options->report_path);
  command->add_option("-o,--output", options->output_path,
                      "Write the tuned configuration for 'frictune simulate --config'")
      ->check(OutputFile());
  command->callback([options, runner, duration] {
    const auto check = [](const char* option, const auto& validate) {
      try {
        validate();
      } catch (const std::invalid_argument& error) {
        throw CLI::ValidationError(option, error.what());
      }
    };
    // A scenario file sets its own durations: a --duration it would not read is a mistake.
    if (duration->count() > 0 && !options->scenarios_path.empty()) {
      throw CLI::ValidationError("--duration", "applies to the default scenarios, while a "
                                               "--scenarios file sets each scenario's "
                                               "scenario.duration");
    }
    // Each option checked alone, so that the message names the option that is wrong.
    const TunerOptions given = options->tuner;
    const auto check_one = [&check](const char* option, auto set) {
      check(option, [&] {
        TunerOptions one;
        set(&one);
        one.Validate();
      });
    };
    check_one("--optimizer", [&](TunerOptions* t) { t->optimizer = given.optimizer; });
    check_one("--population", [&](TunerOptions* t) { t->population = given.population; });
    check_one("--threads", [&](TunerOptions* t) { t->threads = given.threads; });
    // The budget with the optimizer and population it must hold a generation of.
    check_one("--budget", [&](TunerOptions* t) {
      t->optimizer = given.optimizer;
      t->population = given.population;
      t->budget = given.budget;
    });
    check("--duration", [&] { DefaultScenariosJson(options->duration); });
    ObjectiveSettings settings;
    for (const std::string& requirement : options->requirements) {
      check("--require", [&] { ApplyRequirement(requirement, &settings); });
    }
    // The controller, and so its variables' names, may come from --config, read later.
    const bool kind_known = !options->controller.empty() || options->config_path.empty();
    if (!options->variables.empty() && kind_known) {
      const std::string kind =
          options->controller.empty() ? SimulationConfig{}.controller : options->controller;
      check("--variables", [&] { ParseVariables(options->variables, kind); });
    }
    *runner = [options] { return RunTune(*options); };
  });
}

}  // namespace frictune::cli
