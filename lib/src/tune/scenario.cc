#include "frictune/tune/scenario.h"

#include <cstdio>
#include <stdexcept>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/synthetic.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/model_data.h"
#include "frictune/identify/separable_identifier.h"
#include "frictune/validation.h"

namespace frictune {
namespace {

[[noreturn]] void Reject(const std::string& where, const std::string& what) {
  throw std::invalid_argument(where + ": " + what);
}

IdentifiedCompensation CompensationFromJson(const nlohmann::json& json, const std::string& where) {
  if (!json.is_object()) Reject(where, "identified_compensation must be an object");
  IdentifiedCompensation how;
  for (const auto& [key, value] : json.items()) {
    if (key == "speeds" && value.is_string()) {
      how.speeds = value.get<std::string>();
    } else if (key == "noise_sd" && value.is_number()) {
      how.noise_sd = value.get<double>();
    } else if (key == "seed" && value.is_number_unsigned()) {
      how.seed = value.get<std::uint64_t>();
    } else {
      Reject(where, "identified_compensation." + key + " is unknown or badly typed (" +
                        value.dump() + "); the keys are speeds, noise_sd and seed");
    }
  }
  return how;
}

}  // namespace

JointFriction IdentifyCompensation(const JointFriction& plant, const IdentifiedCompensation& how) {
  if (!plant.enabled) {
    throw std::invalid_argument("an identified compensation needs a plant with friction");
  }
  RequireAtLeast("identified_compensation.noise_sd", how.noise_sd, 0.0);
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep(how.speeds);
  if (motion.speeds.size() > kMaxCompensationSpeeds) {
    throw std::invalid_argument("identified_compensation.speeds '" + how.speeds + "' gives " +
                                std::to_string(motion.speeds.size()) + " speeds; a compensation "
                                "sweep needs far fewer (at most " +
                                std::to_string(kMaxCompensationSpeeds) + ")");
  }
  const Measurements sweep = GenerateMeasurements(plant.model, motion, how.noise_sd, how.seed);
  const FrictionModel base;
  const ModelData prepared = PrepareModelData(sweep, base);
  IdentifyProblem problem;
  problem.data = &prepared;
  problem.bounds = DefaultBounds(base, ScaleOf(sweep));
  JointFriction fitted = plant;
  fitted.model.model = base;
  fitted.model.params = SeparableIdentifier({}).Identify(problem).params;
  fitted.model.notes.clear();
  return fitted;
}

std::vector<TuneScenario> ScenariosFromJson(const nlohmann::json& list, const std::string& source,
                                            const SimulationConfig& base) {
  if (!list.is_array() || list.empty()) Reject(source, "scenarios must be a non-empty list");
  std::vector<TuneScenario> scenarios;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& entry = list[i];
    const std::string at = source + ": scenario " + std::to_string(i + 1);
    if (!entry.is_object()) Reject(at, "must be an object");
    TuneScenario scenario;
    if (entry.contains("name") && !entry["name"].is_string()) {
      Reject(at, "name must be a string, while " + entry["name"].dump() + " was given");
    }
    scenario.name = entry.value("name", "scenario " + std::to_string(i + 1));
    const std::string where = source + ": scenario '" + scenario.name + "'";
    for (const auto& [key, value] : entry.items()) {
      if (key != "name" && key != "weight" && key != "set" && key != "identified_compensation" &&
          key != "target_convergence_time") {
        Reject(where, "unknown key '" + key +
                          "' (name, weight, set, identified_compensation, target_convergence_time)");
      }
    }
    const nlohmann::json weight = entry.value("weight", nlohmann::json(1.0));
    if (!weight.is_number()) Reject(where, "weight must be a number, while " + weight.dump() + " was given");
    scenario.weight = weight.get<double>();
    try {
      RequireAbove("weight", scenario.weight, 0.0);
    } catch (const std::invalid_argument& error) {
      Reject(where, error.what());
    }
    if (entry.contains("target_convergence_time")) {
      const nlohmann::json& target = entry["target_convergence_time"];
      if (!target.is_number() || !(target.get<double>() >= 0.0)) {
        Reject(where, "target_convergence_time must be a number >= 0, while " + target.dump() +
                          " was given");
      }
      scenario.target_convergence_time = target.get<double>();
    }
    scenario.config = base;
    scenario.overrides = entry.value("set", nlohmann::json::object());
    if (scenario.overrides.is_object() && scenario.overrides.contains("controller") &&
        scenario.overrides["controller"].is_object() &&
        scenario.overrides["controller"].contains("kind")) {
      Reject(where, "sets controller.kind, which --controller decides for every scenario: the "
                    "gains tuned would not reach a scenario that runs another controller");
    }
    ApplyConfigJson(scenario.overrides, where, &scenario.config);
    try {
      ResolveFriction(&scenario.config);
      if (entry.contains("identified_compensation")) {
        scenario.config.compensation_friction =
            IdentifyCompensation(scenario.config.plant_friction,
                                 CompensationFromJson(entry["identified_compensation"], where));
      }
    } catch (const std::invalid_argument& error) {
      Reject(where, error.what());
    }
    scenarios.push_back(std::move(scenario));
  }
  return scenarios;
}

namespace {

// A gear-mesh ripple of the joint angle that the compensated model does not know: one
// harmonic of 0.58 N*m, about 9 % of Table 2's friction at the reference's speeds (6.2 to
// 6.4 N*m at 0.1 rad/s), every 20 mrad (5 Hz at that peak speed).
constexpr const char* kUnmodelledRipple =
    "position-ripple:harmonics=1,ripple_period=0.02,ripple_a1=0.5,ripple_b1=0.3";

}  // namespace

nlohmann::json DefaultScenariosJson(double duration) {
  RequireAbove("scenario duration", duration, 0.0);
  nlohmann::json list = nlohmann::json::array();
  for (const double error : {0.0, 0.03}) {
    for (const double payload : {0.5, 1.0, 1.5}) {
      char name[64];
      std::snprintf(name, sizeof name, "%.1f kg, %s", payload,
                    error > 0.0 ? "30 mrad error" : "paper start");
      list.push_back({{"name", name},
                      {"set",
                       {{"plant", {{"payload", payload}}},
                        {"scenario", {{"duration", duration}, {"initial_angle", error}}}}}});
    }
  }
  list.push_back({{"name", "1.0 kg, 30 mrad, identified compensation"},
                  {"set",
                   {{"plant", {{"payload", 1.0}}},
                    {"scenario", {{"duration", duration}, {"initial_angle", 0.03}}}}},
                  {"identified_compensation", nlohmann::json::object()}});
  list.push_back({{"name", "1.0 kg, 30 mrad, unmodelled ripple"},
                  {"set",
                   {{"plant", {{"payload", 1.0}}},
                    {"scenario", {{"duration", duration}, {"initial_angle", 0.03}}},
                    {"friction", {{"unmodelled_effects", kUnmodelledRipple}}}}}});
  list.push_back({{"name", "1.0 kg, disturbance"},
                  {"set",
                   {{"plant", {{"payload", 1.0}}},
                    {"scenario", {{"duration", duration}}},
                    {"disturbance",
                     {{"kind", "sum"},
                      {"step_torque", 2.0},
                      {"step_time", 0.5 * duration},
                      {"sine_amplitude", 1.0},
                      {"sine_frequency", 0.5},
                      {"noise_sd", 0.5}}}}}});
  return list;
}

}  // namespace frictune
