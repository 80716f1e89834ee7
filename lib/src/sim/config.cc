#include "frictune/sim/config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/validation.h"

namespace frictune {
namespace {

using Kind = SwitchingFunction::Kind;

std::string SwitchingName(Kind kind) { return kind == Kind::kSign ? "sgn" : "sat"; }

ConfigField* FindField(std::vector<ConfigField>& fields, const std::string& key) {
  for (ConfigField& field : fields) {
    if (field.key == key) return &field;
  }
  return nullptr;
}

[[noreturn]] void RejectType(const std::string& key, const char* expected, const std::string& seen) {
  throw std::invalid_argument(key + " must be " + expected + ", while " + seen + " was given");
}

// The value as JSON text for a message; bytes that are not UTF-8 are shown as U+FFFD
// (a plain dump throws on them).
std::string Show(const nlohmann::json& value) {
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void Assign(const ConfigField& field, const nlohmann::json& value) {
  const std::string& key = field.key;
  const std::string seen = Show(value);
  std::visit(
      [&](auto* target) {
        using T = std::remove_pointer_t<decltype(target)>;
        if constexpr (std::is_same_v<T, double>) {
          if (!value.is_number()) RejectType(key, "a number", seen);
          // A JSON text has no NaN, but a document built in code may hold one.
          if (!std::isfinite(value.get<double>())) {
            RejectType(key, "a finite number", "NaN or infinity");
          }
          *target = value.get<double>();
        } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
          // A whole number, also as a JSON writer may put it: 4.0, 1e3.
          const double number = value.is_number() ? value.get<double>() : 0.5;
          const double limit = std::is_same_v<T, int> ? 0x1p31 : 0x1p64;  // beyond the type
          if (!value.is_number() || std::floor(number) != number) {
            RejectType(key, "a whole number", seen);
          }
          if (std::abs(number) >= limit) {
            RejectType(key, std::is_same_v<T, int> ? "a whole number below 2^31"
                                                   : "a whole number below 2^64", seen);
          }
          const bool negative = value.is_number_float() ? number < 0.0
                                                        : !value.is_number_unsigned() &&
                                                              value.get<long long>() < 0;
          if (std::is_same_v<T, std::uint64_t> && negative) {
            RejectType(key, "a whole number >= 0", seen);
          }
          *target = value.is_number_integer() ? value.get<T>() : static_cast<T>(number);
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (!value.is_string()) RejectType(key, "a string", seen);
          // The configuration is written back as JSON, which holds only UTF-8.
          if (seen != value.dump(-1, ' ', false, nlohmann::json::error_handler_t::ignore)) {
            RejectType(key, "UTF-8 text", seen);
          }
          *target = value.get<std::string>();
        } else {
          if (!value.is_string()) RejectType(key, "sat or sgn", seen);
          *target = SwitchingFunction::KindFromName(key, value.get<std::string>());
        }
      },
      field.target);
}

// Text from the command line: numbers parsed in full, "nan" and "1e400" refused with the
// text as typed, everything else as a string.
nlohmann::json ParseOverrideValue(const ConfigField& field, const std::string& text) {
  if (std::holds_alternative<std::string*>(field.target) ||
      std::holds_alternative<Kind*>(field.target)) {
    return text;
  }
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') RejectType(field.key, "a number", "'" + text + "'");
  if (!std::isfinite(number)) RejectType(field.key, "a finite number", "'" + text + "'");
  if (std::holds_alternative<double*>(field.target)) return number;
  const long long integer = std::strtoll(text.c_str(), &end, 10);
  if (*end != '\0') RejectType(field.key, "an integer", "'" + text + "'");
  return integer;
}

// "unknown key 'plant.payloda' (did you mean plant.payload? the keys are ...)", the
// suggestion from `fields`, the keys it may be a slip for.
std::string UnknownKey(const std::string& key, const std::vector<ConfigField>& fields) {
  std::vector<std::string> keys;
  for (const ConfigField& field : fields) keys.push_back(field.key);
  const std::string suggestion = DidYouMean(key, keys);
  return "unknown key '" + key + "' (" + (suggestion.empty() ? "" : suggestion + " ") +
         "the keys are those of data/picking_manipulator.json)";
}

[[noreturn]] void RejectUnknown(const std::string& source, const std::string& key,
                                const std::vector<ConfigField>& fields) {
  throw std::invalid_argument(source + ": " + UnknownKey(key, fields));
}

}  // namespace

std::vector<ConfigField> ConfigFields(SimulationConfig& c) {
  return {
      {"plant.rotor_inertia", "kg*m^2", &c.plant.rotor_inertia},
      {"plant.arm_mass", "kg", &c.plant.arm_mass},
      {"plant.arm_length", "m", &c.plant.arm_length},
      {"plant.arm_center_of_mass", "m", &c.plant.arm_center_of_mass},
      {"plant.arm_inertia", "kg*m^2", &c.plant.arm_inertia},
      {"plant.payload", "kg", &c.plant.payload},
      {"plant.gravity", "m/s^2", &c.plant.gravity},
      {"drive.gear_ratio", "-", &c.drive.gear_ratio},
      {"drive.efficiency", "-", &c.drive.efficiency},
      {"drive.torque_constant", "N*m/A", &c.drive.torque_constant},
      {"drive.current_limit", "A", &c.control.current_limit},
      {"equilibrator.initial_pressure", "Pa", &c.equilibrator.initial_pressure},
      {"equilibrator.piston_area", "m^2", &c.equilibrator.piston_area},
      {"equilibrator.initial_gas_volume", "m^3", &c.equilibrator.initial_gas_volume},
      {"equilibrator.polytropic_index", "-", &c.equilibrator.polytropic_index},
      {"equilibrator.lever_arm", "m", &c.equilibrator.lever_arm},
      {"equilibrator.neutral_angle", "rad", &c.equilibrator.neutral_angle},
      {"equilibrator.stroke", "m", &c.equilibrator.stroke},
      {"friction.model", "-", &c.friction_model},
      {"friction.compensation", "-", &c.friction_compensation},
      {"friction.unmodelled_effects", "-", &c.friction_unmodelled_effects},
      {"friction.zero_speed_band", "rad/s", &c.zero_speed_band},
      {"friction.temperature", "degC", &c.friction_temperature},
      {"control.sample_time", "s", &c.control.sample_time},
      {"control.substeps", "-", &c.control.substeps},
      {"sensor.kind", "-", &c.sensor.kind},
      {"sensor.resolution", "rad", &c.sensor.resolution},
      {"sensor.noise_sd", "rad", &c.sensor.noise_sd},
      {"sensor.speed_filter_time_constant", "s", &c.sensor.speed_filter_time_constant},
      {"controller.kind", "-", &c.controller},
      {"controller.nominal_payload", "kg", &c.nominal_payload},
      {"anftsm.a1", "-", &c.anftsm.a1},
      {"anftsm.a2", "-", &c.anftsm.a2},
      {"anftsm.k1", "1/rad", &c.anftsm.k1},
      {"anftsm.k2", "s^1.5/rad^0.5", &c.anftsm.k2},
      {"anftsm.k", "1/s^2", &c.anftsm.k},
      {"anftsm.eta", "rad/s^2", &c.anftsm.eta},
      {"anftsm.gamma", "1/s^4", &c.anftsm.gamma},
      {"anftsm.initial_estimate", "rad/s^2", &c.anftsm.initial_estimate},
      {"anftsm.estimate_limit", "rad/s^2", &c.anftsm.estimate_limit},
      {"anftsm.adaptation_dead_zone", "rad", &c.anftsm.adaptation_dead_zone},
      {"anftsm.switching", "-", &c.anftsm.switching.kind},
      {"anftsm.boundary_layer", "rad", &c.anftsm.switching.boundary_layer},
      {"smc.lambda", "1/s", &c.smc.lambda},
      {"smc.k", "1/s", &c.smc.k},
      {"smc.switching_gain", "rad/s^2", &c.smc.switching.gain},
      {"smc.eta", "rad/s^2", &c.smc.switching.eta},
      {"smc.switching", "-", &c.smc.switching.function.kind},
      {"smc.boundary_layer", "rad/s", &c.smc.switching.function.boundary_layer},
      {"tsm.alpha", "rad^(2/7)/s", &c.tsm.alpha},
      {"tsm.q", "-", &c.tsm.q},
      {"tsm.p", "-", &c.tsm.p},
      {"tsm.switching_gain", "rad/s^2", &c.tsm.switching.gain},
      {"tsm.eta", "rad/s^2", &c.tsm.switching.eta},
      {"tsm.error_floor", "rad", &c.tsm.error_floor},
      {"tsm.switching", "-", &c.tsm.switching.function.kind},
      {"tsm.boundary_layer", "rad/s", &c.tsm.switching.function.boundary_layer},
      {"ntsm.beta", "rad^(2/3) s^(-5/3)", &c.ntsm.beta},
      {"ntsm.p", "-", &c.ntsm.p},
      {"ntsm.q", "-", &c.ntsm.q},
      {"ntsm.switching_gain", "rad/s^2", &c.ntsm.switching.gain},
      {"ntsm.eta", "rad/s^2", &c.ntsm.switching.eta},
      {"ntsm.switching", "-", &c.ntsm.switching.function.kind},
      {"ntsm.boundary_layer", "rad", &c.ntsm.switching.function.boundary_layer},
      {"pid.kp", "1/s^2", &c.pid.kp},
      {"pid.ki", "1/s^3", &c.pid.ki},
      {"pid.kd", "1/s", &c.pid.kd},
      {"reference.kind", "-", &c.reference.kind},
      {"reference.amplitude", "rad", &c.reference.amplitude},
      {"reference.angular_frequency", "rad/s", &c.reference.angular_frequency},
      {"reference.offset", "rad", &c.reference.offset},
      {"reference.start_time", "s", &c.reference.start_time},
      {"reference.move_time", "s", &c.reference.move_time},
      {"disturbance.kind", "-", &c.disturbance.kind},
      {"disturbance.step_torque", "N*m", &c.disturbance.step_torque},
      {"disturbance.step_time", "s", &c.disturbance.step_time},
      {"disturbance.sine_amplitude", "N*m", &c.disturbance.sine_amplitude},
      {"disturbance.sine_frequency", "Hz", &c.disturbance.sine_frequency},
      {"disturbance.noise_sd", "N*m", &c.disturbance.noise_sd},
      {"disturbance.noise_bandwidth", "Hz", &c.disturbance.noise_bandwidth},
      {"metrics.tolerance", "rad", &c.metrics.tolerance},
      {"metrics.steady_start", "s", &c.metrics.steady_start},
      {"scenario.duration", "s", &c.scenario.duration},
      {"scenario.initial_angle", "rad", &c.scenario.initial_angle},
      {"scenario.initial_speed", "rad/s", &c.scenario.initial_speed},
      {"scenario.seed", "-", &c.scenario.seed},
  };
}

void ApplyConfigJson(const nlohmann::json& json, const std::string& source,
                     SimulationConfig* config) {
  if (!json.is_object()) throw std::invalid_argument(source + ": expected a JSON object");
  std::vector<ConfigField> fields = ConfigFields(*config);
  for (const auto& [section, keys] : json.items()) {
    if (section == "about") continue;  // the file's description
    if (!keys.is_object()) {
      std::vector<std::string> sections;
      for (const ConfigField& field : fields) {
        const std::string own = field.key.substr(0, field.key.find('.'));
        if (std::find(sections.begin(), sections.end(), own) == sections.end()) {
          sections.push_back(own);
        }
      }
      if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
        const std::string suggestion = DidYouMean(section, sections);
        throw std::invalid_argument(source + ": unknown section '" + section + "' (" +
                                    (suggestion.empty() ? "" : suggestion + " ") +
                                    "the sections are those of data/picking_manipulator.json)");
      }
      throw std::invalid_argument(source + ": section '" + section +
                                  "' must be an object of keys, as in "
                                  "data/picking_manipulator.json");
    }
    for (const auto& [name, entry] : keys.items()) {
      const std::string key = section + "." + name;
      const ConfigField* field = FindField(fields, key);
      if (!field) RejectUnknown(source, key, fields);
      const bool documented = entry.is_object();
      if (documented && !entry.contains("value")) {
        throw std::invalid_argument(source + ": " + key + " has no \"value\"");
      }
      // frictune reads SI units only: a value in another unit would be misread, not
      // converted.
      if (documented && entry.contains("unit") &&
          !(entry.at("unit").is_string() && entry.at("unit").get<std::string>() == field->unit)) {
        throw std::invalid_argument(source + ": " + key + " is read in " + field->unit +
                                    ", while its \"unit\" says " + entry.at("unit").dump() +
                                    ": give the value in " + field->unit +
                                    " (or leave \"unit\" out)");
      }
      if (section == "friction") config->friction_resolved = false;
      try {
        Assign(*field, documented ? entry.at("value") : entry);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(source + ": " + error.what());
      }
    }
  }
}

void ApplyConfigOverride(const std::string& assignment, SimulationConfig* config) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos) {
    throw std::invalid_argument("setting '" + assignment + "' must have the form key=value");
  }
  const std::string key = assignment.substr(0, equals);
  std::vector<ConfigField> fields = ConfigFields(*config);
  const ConfigField* field = FindField(fields, key);
  if (!field) throw std::invalid_argument(UnknownKey(key, fields));  // the caller names the source
  Assign(*field, ParseOverrideValue(*field, assignment.substr(equals + 1)));
  if (key.rfind("friction.", 0) == 0) config->friction_resolved = false;
}

namespace {

JointFriction FrictionFrom(const std::string& source, const SimulationConfig& config) {
  JointFriction friction;
  friction.zero_speed_band = config.zero_speed_band;
  friction.temperature = config.friction_temperature;
  if (source == "none" || source == "off") {
    friction.enabled = false;
  } else if (source == "paper-table2") {
    friction.model = PaperTable2Model();
  } else {
    // A slip of a preset's name is not a missing file.
    std::error_code error;
    const std::string suggestion = DidYouMean(source, {"paper-table2", "none", "off"});
    if (!suggestion.empty() && !std::filesystem::exists(source, error)) {
      throw std::invalid_argument(source + ": cannot open file (" + suggestion +
                                  " a fit JSON, or paper-table2, none or off)");
    }
    friction.model = ParameterizedModelFromJson(ReadJsonFile(source), source);
  }
  return friction;
}

// The sizes of the commanded motion that default effect sizes scale to (synthetic.h):
// x_d, x_d' and x_d'' at 1,001 instants over the scenario, the span taken from the
// initial angle on; the payload and the gearbox temperature.
MotionSizes CommandedSizes(const SimulationConfig& config) {
  RequireAbove("scenario.duration", config.scenario.duration, 0.0);
  RequireFinite("scenario.initial_angle", config.scenario.initial_angle);
  config.reference.Validate();
  MotionSizes sizes;
  double low = config.scenario.initial_angle, high = low;
  constexpr int kIntervals = 1000;
  for (int i = 0; i <= kIntervals; ++i) {
    const ReferenceSample x = config.reference.At(config.scenario.duration * i / kIntervals);
    sizes.max_speed = std::max(sizes.max_speed, std::abs(x.speed));
    sizes.max_acceleration = std::max(sizes.max_acceleration, std::abs(x.acceleration));
    low = std::min(low, x.angle);
    high = std::max(high, x.angle);
  }
  sizes.position_span = high - low;
  sizes.max_load = config.plant.payload;
  sizes.mean_temperature = config.friction_temperature;
  return sizes;
}

// `modelled` with friction.unmodelled_effects added: the plant's friction.
JointFriction WithUnmodelledEffects(JointFriction modelled, const SimulationConfig& config) {
  const std::string& list = config.friction_unmodelled_effects;
  if (list.empty()) return modelled;
  const std::string key = "friction.unmodelled_effects";
  if (!modelled.enabled) {
    throw std::invalid_argument(key + " '" + list + "' needs a plant with friction, while " +
                                "friction.model is '" + config.friction_model + "'");
  }
  const auto naming_the_key = [&key, &list](const auto& step) {
    try {
      return step();
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(key + " '" + list + "': " + error.what());
    }
  };
  const std::vector<HiddenEffect> hidden = naming_the_key([&list] {
    std::vector<HiddenEffect> effects;
    for (const std::string& item : SplitText(list, ';')) effects.push_back(ParseHiddenEffect(item));
    return effects;
  });
  const MotionSizes sizes = CommandedSizes(config);  // its errors name their own keys
  modelled.model =
      naming_the_key([&] { return WithHiddenEffects(modelled.model, hidden, sizes); });
  return modelled;
}

}  // namespace

void ResolveFriction(SimulationConfig* config) {
  const JointFriction modelled = FrictionFrom(config->friction_model, *config);
  config->plant_friction = WithUnmodelledEffects(modelled, *config);
  const std::string& compensation = config->friction_compensation;
  config->compensation_friction = compensation == "model" || compensation == "on"
                                      ? modelled
                                      : FrictionFrom(compensation, *config);
  config->friction_resolved = true;
}

nlohmann::json ConfigToJson(const SimulationConfig& config) {
  SimulationConfig copy = config;
  nlohmann::json json = nlohmann::json::object();
  for (const ConfigField& field : ConfigFields(copy)) {
    const std::size_t dot = field.key.find('.');
    nlohmann::json& slot = json[field.key.substr(0, dot)][field.key.substr(dot + 1)];
    std::visit(
        [&slot](auto* target) {
          using T = std::remove_pointer_t<decltype(target)>;
          if constexpr (std::is_same_v<T, Kind>) {
            slot = SwitchingName(*target);
          } else {
            slot = *target;
          }
        },
        field.target);
  }
  return json;
}

}  // namespace frictune
