#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/control/anftsm.h"
#include "frictune/control/nonsingular_terminal_sliding_mode.h"
#include "frictune/control/pid.h"
#include "frictune/control/sliding_mode.h"
#include "frictune/control/terminal_sliding_mode.h"
#include "frictune/data/drive.h"
#include "frictune/plant/disturbance.h"
#include "frictune/plant/equilibrator.h"
#include "frictune/plant/manipulator.h"
#include "frictune/sim/encoder.h"
#include "frictune/sim/metrics.h"
#include "frictune/sim/reference.h"
#include "frictune/sim/simulator.h"

namespace frictune {

// Everything a closed-loop run needs. The defaults are the paper's values where it gives
// them and frictune's assumptions elsewhere (docs/assumptions.md); the configuration file
// data/picking_manipulator.json holds the same values with a unit and a note on each.
struct ScenarioSettings {
  double duration = 10.0;       // simulated time [s], > 0
  double initial_angle = 0.0;   // x(0) [rad]
  double initial_speed = 0.0;   // x'(0) [rad/s]
  std::uint64_t seed = 1;       // noise seed (disturbance noise, encoder noise)
};

struct SimulationConfig {
  ManipulatorParameters plant;           // keys plant.*
  Drive drive;                           // drive.gear_ratio, efficiency, torque_constant
  EquilibratorParameters equilibrator;   // equilibrator.*
  DigitalControlSettings control;        // control.sample_time, control.substeps,
                                         // drive.current_limit
  // friction.model: "paper-table2", "none" or an identify JSON (its model and params,
  // effects included); the plant's.
  std::string friction_model = "paper-table2";
  // friction.compensation: "model" or "on" (friction.model, without the unmodelled
  // effects), "off", or an identify JSON: the controller may compensate with another
  // model than the plant's.
  std::string friction_compensation = "model";
  // friction.unmodelled_effects: effects the plant's friction has beyond friction.model
  // and that "model" compensation leaves out, as `frictune generate --effect` names them
  // and separated by ';', e.g. "position-ripple:harmonics=1,ripple_a1=0.5;stribeck-exponent".
  // A parameter not given takes generate's default size (synthetic.h) for the commanded
  // motion over the scenario (its peak speed, span and peak acceleration), the payload
  // and friction.temperature, fixed when the friction is resolved. Empty: none.
  std::string friction_unmodelled_effects;
  double zero_speed_band = 0.005;        // friction.zero_speed_band [rad/s], > 0
  double friction_temperature = 25.0;    // friction.temperature: the gearbox's [degC]
  // The two frictions resolved from the settings above (ResolveFriction), so that a run
  // reads no file; `friction_resolved` is false until then and after any friction.* key
  // changes.
  JointFriction plant_friction;
  JointFriction compensation_friction;
  bool friction_resolved = false;
  std::string controller = "anftsm";     // controller.kind: anftsm | smc | tsm | ntsm | pid
  double nominal_payload = 0.0;          // controller.nominal_payload: what it assumes [kg]
  AnftsmSettings anftsm;
  SlidingModeSettings smc;
  TerminalSlidingModeSettings tsm;
  NonsingularTerminalSlidingModeSettings ntsm;
  PidSettings pid;
  SensorSettings sensor;
  ReferenceSettings reference;
  DisturbanceParameters disturbance;
  MetricsSettings metrics;
  ScenarioSettings scenario;
};

// One setting by its dotted key, e.g. "plant.payload".
struct ConfigField {
  std::string key;
  std::string unit;  // SI, as data/picking_manipulator.json writes it; "-" for none
  std::variant<double*, int*, std::uint64_t*, std::string*, SwitchingFunction::Kind*> target;
};
std::vector<ConfigField> ConfigFields(SimulationConfig& config);

// Reads a configuration file: sections of keys, each {"value": ..., "unit": "...",
// "note": "..."} or a bare value. Keys not given keep their defaults. Throws
// std::invalid_argument naming `source` and the unknown key or the badly typed value.
void ApplyConfigJson(const nlohmann::json& json, const std::string& source,
                     SimulationConfig* config);
// Applies "key=value", e.g. "plant.payload=1.5". Throws std::invalid_argument naming the
// key for an unknown key or a value of the wrong type.
void ApplyConfigOverride(const std::string& assignment, SimulationConfig* config);
// Resolves friction.model, friction.unmodelled_effects and friction.compensation into the
// plant's and the controller's friction models (reading a fit file once), and marks them
// resolved. Throws std::invalid_argument naming the file or the bad value.
void ResolveFriction(SimulationConfig* config);

// The settings as {section: {key: value}}.
nlohmann::json ConfigToJson(const SimulationConfig& config);

}  // namespace frictune
