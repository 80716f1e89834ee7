#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace frictune {

// One operating point a tune must handle: a complete closed-loop configuration and its
// weight. The plant's friction and the friction the controller compensates with are
// separate models, resolved once into the configuration (ResolveFriction) and shared by
// every run of the tune, so a scenario can give the controller a model as wrong as a real
// identification leaves it.
struct TuneScenario {
  std::string name;
  double weight = 1.0;        // > 0; the worst case compares weight * cost
  SimulationConfig config;    // its friction resolved: plant_friction, compensation_friction
  nlohmann::json overrides;   // what the scenario changes in the base, as config JSON
  // A convergence time to match [s] (calibration against a reported one), or none.
  std::optional<double> target_convergence_time;
};

// Compensation from an identification: a constant-speed sweep of the plant's friction
// (whatever its effects) with Gaussian torque noise, fitted with the base Stribeck model by
// the exact separable least squares. The controller then compensates with the fit, not the
// truth, as after a real identification; a plant with effects is compensated by the base
// model alone.
struct IdentifiedCompensation {
  std::string speeds = "log:0.02:5:10";  // ParseSpeedSweep specification (20 speeds)
  double noise_sd = 0.5;                 // torque noise [N*m], >= 0
  std::uint64_t seed = 7;
};
// A sweep's speeds at most, both directions counted: a real identification sweep has tens,
// and a fit to more only costs time when each tune starts.
constexpr std::size_t kMaxCompensationSpeeds = 2000;
// The friction fitted to the sweep; throws std::invalid_argument for a disabled plant
// friction or a bad setting.
JointFriction IdentifyCompensation(const JointFriction& plant, const IdentifiedCompensation& how);

// Scenarios from a JSON list, each
//   {"name": "...", "weight": 1, "set": {section: {key: value}},
//    "identified_compensation": {"speeds": "...", "noise_sd": 0.5, "seed": 7},
//    "target_convergence_time": 1.1}
// where "set" changes the base configuration as a configuration file would, and the
// optional "identified_compensation" replaces the compensated friction by a fit
// (IdentifyCompensation). "weight" defaults to 1, "set" to nothing. Throws
// std::invalid_argument naming `source`, the scenario and the bad key or value.
std::vector<TuneScenario> ScenariosFromJson(const nlohmann::json& list, const std::string& source,
                                            const SimulationConfig& base);

// The default set as ScenariosFromJson reads it, each run for `duration` [s] on the base
// configuration's reference:
//   payloads 0.5, 1.0 and 1.5 kg, each from the paper's start (x(0) = 0) and from a
//   30 mrad initial error; 1.0 kg from 30 mrad with the controller compensating a fit
//   identified from a noisy sweep (IdentifiedCompensation's defaults) instead of the
//   plant's friction; 1.0 kg from 30 mrad with a position ripple in the plant's friction
//   that the compensation leaves out (friction.unmodelled_effects); 1.0 kg under a
//   disturbance (a 2 N*m step at half the duration, a 1 N*m 0.5 Hz sinusoid and 0.5 N*m
//   band-limited noise). All weights 1.
nlohmann::json DefaultScenariosJson(double duration = 4.0);

}  // namespace frictune
