#include "frictune/friction/synthetic.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "frictune/data/parse_number.h"
#include "frictune/validation.h"

namespace frictune {
namespace {

struct Motion {
  std::vector<double> speed, acceleration;
};

// The passes of a motion: one per payload and repeat.
std::size_t PassesOf(const SyntheticMotion& m) {
  return m.loads.size() * static_cast<std::size_t>(m.repeats);
}

// Speed and acceleration at every sample of the whole motion, its passes one after the
// other. A pass of segments starts and ends at rest (after the last speed it ramps down as
// it ramped up), and a sinusoid or triangle wave runs on through the passes, so that the
// speed of a time-ordered log never jumps from one pass to the next. A sweep's constant
// speeds are steady-state runs, with no motion between them.
Motion Trace(const SyntheticMotion& m) {
  Motion trace;
  const double dt = m.sample_time;
  const std::size_t passes = PassesOf(m);
  switch (m.kind) {
    case SyntheticMotion::Kind::kSweep:
      for (std::size_t pass = 0; pass < passes; ++pass) {
        for (double v : m.speeds) {
          for (int k = 0; k < m.samples_per_speed; ++k) {
            trace.speed.push_back(v);
            trace.acceleration.push_back(0.0);
          }
        }
      }
      break;
    case SyntheticMotion::Kind::kSegments: {
      const int ramp = static_cast<int>(std::lround(m.ramp_time / dt));
      auto ramp_to = [&trace, ramp, dt](double from, double to) {
        for (int k = 1; k <= ramp; ++k) {
          trace.speed.push_back(from + (to - from) * k / (ramp + 1));
          trace.acceleration.push_back((to - from) / ((ramp + 1) * dt));
        }
      };
      for (std::size_t pass = 0; pass < passes; ++pass) {
        double previous = 0.0;
        for (double v : m.speeds) {
          ramp_to(previous, v);
          for (int k = 0; k < m.samples_per_speed; ++k) {
            trace.speed.push_back(v);
            trace.acceleration.push_back(0.0);
          }
          previous = v;
        }
        ramp_to(previous, 0.0);
      }
      break;
    }
    case SyntheticMotion::Kind::kSinusoid:
    case SyntheticMotion::Kind::kReversals: {
      const long samples = std::max(1L, std::lround(m.duration / dt)) * static_cast<long>(passes);
      const double w = 2.0 * M_PI * m.frequency;
      for (long k = 0; k < samples; ++k) {
        // Half a sample late, so no sample falls on a zero crossing.
        const double t = (k + 0.5) * dt;
        if (m.kind == SyntheticMotion::Kind::kSinusoid) {
          trace.speed.push_back(m.peak_speed * std::sin(w * t));
          trace.acceleration.push_back(m.peak_speed * w * std::cos(w * t));
        } else {
          // Triangle wave of period 1 / frequency starting at -peak_speed.
          const double phase = std::fmod(t * m.frequency, 1.0);
          const double up = phase < 0.5;
          trace.speed.push_back(m.peak_speed * (up ? 4.0 * phase - 1.0 : 3.0 - 4.0 * phase));
          trace.acceleration.push_back((up ? 4.0 : -4.0) * m.peak_speed * m.frequency);
        }
      }
      break;
    }
  }
  return trace;
}

void Validate(const SyntheticMotion& m) {
  RequireAbove("sample_time", m.sample_time, 0.0);
  if (m.kind == SyntheticMotion::Kind::kSweep || m.kind == SyntheticMotion::Kind::kSegments) {
    if (m.speeds.empty()) throw std::invalid_argument("the motion has no speeds");
    if (m.samples_per_speed < 1) {
      throw std::invalid_argument("samples per speed must be >= 1, while " +
                                  std::to_string(m.samples_per_speed) + " was given");
    }
    RequireAtLeast("ramp_time", m.ramp_time, 0.0);
  } else {
    RequireAbove("duration", m.duration, 0.0);
    RequireAbove("peak_speed", m.peak_speed, 0.0);
    RequireAbove("frequency", m.frequency, 0.0);
  }
  RequireFinite("start_position", m.start_position);
  RequireFinite("temperature_start", m.temperature_start);
  RequireFinite("temperature_end", m.temperature_end);
  if (m.loads.empty()) throw std::invalid_argument("the motion has no payloads");
  if (m.repeats < 1) {
    throw std::invalid_argument("repeats must be >= 1, while " + std::to_string(m.repeats) +
                                " was given");
  }
  for (double load : m.loads) RequireAtLeast("load", load, 0.0);
  CheckSyntheticColumns(m.columns);
}

}  // namespace

MotionSizes SizesOf(const SyntheticMotion& motion) {
  Validate(motion);
  const Motion trace = Trace(motion);
  MotionSizes sizes;
  double position = motion.start_position, low = position, high = position;
  for (std::size_t k = 0; k < trace.speed.size(); ++k) {
    sizes.max_speed = std::max(sizes.max_speed, std::abs(trace.speed[k]));
    sizes.max_acceleration = std::max(sizes.max_acceleration, std::abs(trace.acceleration[k]));
    position += trace.speed[k] * motion.sample_time;
    low = std::min(low, position);
    high = std::max(high, position);
  }
  sizes.position_span = high - low;
  for (double load : motion.loads) sizes.max_load = std::max(sizes.max_load, load);
  sizes.mean_temperature = 0.5 * (motion.temperature_start + motion.temperature_end);
  return sizes;
}

namespace {

// The default values of one effect's parameters, in its layout order (synthetic.h); NaN
// for a size that scales to a speed when the motion does not move.
std::vector<double> DefaultEffectValues(const Effect& effect, const double* base,
                                        const MotionSizes& sizes) {
  using S = StribeckParameters;
  const double fc[2] = {base[S::kFcPos], base[S::kFcNeg]};
  const double sigma[2] = {base[S::kSigmaPos], base[S::kSigmaNeg]};
  const double fc_bar = 0.5 * (fc[0] + fc[1]);
  const double fs_bar = 0.5 * (base[S::kFsPos] + base[S::kFsNeg]);
  const double sigma_bar = 0.5 * (sigma[0] + sigma[1]);
  const double v_max = sizes.max_speed > 0.0 ? sizes.max_speed : std::nan("");
  switch (effect.kind) {
    case EffectKind::kStribeckExponent:
      return {1.0, 1.0};
    case EffectKind::kQuadraticViscous: {
      std::vector<double> values;
      for (int b = 0; b < 2; ++b) values.push_back(0.1 * (fc[b] + sigma[b] * v_max) / (v_max * v_max));
      return values;
    }
    case EffectKind::kPositionRipple: {
      std::vector<double> values = {sizes.position_span > 0.0 ? sizes.position_span / 10.0
                                                              : 2.0 * M_PI / 50.0};
      for (int k = 1; k <= effect.harmonics; ++k) {
        values.push_back(0.05 * fc_bar / k);
        values.push_back(0.03 * fc_bar / k);
      }
      return values;
    }
    case EffectKind::kTemperature:
      return {-0.002 * fc_bar, -0.01 * sigma_bar};
    case EffectKind::kLoadDependent: {
      const double load = std::max(sizes.max_load, 1.0);
      return {0.3 * fc_bar / load, 0.3 * fs_bar / load};
    }
    case EffectKind::kInertia:
      return {0.2 * fc_bar / std::max(sizes.max_acceleration, 1.0)};
    case EffectKind::kLugre: {
      const double sigma0 = fs_bar / 1e-3;
      return {sigma0, sigma0 * 1e-3};
    }
  }
  return {};
}

// The parameters of one effect alone, in its layout order.
std::vector<std::string> EffectParameterNames(const Effect& effect) {
  const std::vector<std::string> names = FrictionModel({effect}).ParameterNames();
  return {names.begin() + StribeckParameters::kSize, names.end()};
}

// WithDefaultEffects without its check: a size the motion cannot give stays NaN.
ParameterizedModel WithEffectDefaults(const ParameterizedModel& base,
                                      const std::vector<Effect>& effects,
                                      const MotionSizes& sizes) {
  ParameterizedModel result;
  result.notes = base.notes;
  result.model = base.model;
  std::vector<std::pair<std::string, double>> values;
  const std::vector<std::string> base_names = base.model.ParameterNames();
  for (std::size_t i = 0; i < base_names.size(); ++i) values.emplace_back(base_names[i], base.params[i]);
  for (Effect effect : effects) {
    if (effect.kind == EffectKind::kTemperature && !std::isfinite(effect.reference_temperature)) {
      effect.reference_temperature = sizes.mean_temperature;
    }
    result.model = result.model.With(effect);
    const std::vector<double> defaults = DefaultEffectValues(effect, base.params.data(), sizes);
    const std::vector<std::string> names = EffectParameterNames(effect);
    for (std::size_t i = 0; i < names.size(); ++i) values.emplace_back(names[i], defaults[i]);
  }
  // The model keeps its effects in canonical order: place every value by name.
  for (const std::string& name : result.model.ParameterNames()) {
    for (const auto& [known, value] : values) {
      if (known == name) result.params.push_back(value);
    }
  }
  return result;
}

// Throws std::invalid_argument naming a parameter left NaN by WithEffectDefaults.
void RequireSized(const ParameterizedModel& model) {
  const std::vector<std::string> names = model.model.ParameterNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (std::isnan(model.params[i])) {
      throw std::invalid_argument("the default size of " + names[i] +
                                  " scales to the motion's peak speed, which is zero; give " +
                                  names[i] + " a value");
    }
  }
}

}  // namespace

ParameterizedModel WithDefaultEffects(const ParameterizedModel& base,
                                      const std::vector<Effect>& effects,
                                      const MotionSizes& sizes) {
  ParameterizedModel result = WithEffectDefaults(base, effects, sizes);
  RequireSized(result);
  return result;
}

HiddenEffect ParseHiddenEffect(const std::string& specification) {
  const auto colon = specification.find(':');
  const std::string name = specification.substr(0, colon);
  HiddenEffect hidden;
  Effect probe = ParseEffect(name);
  // Any parameter the effect can have, whatever its options (the most ripple harmonics).
  probe.harmonics = 8;
  const std::vector<std::string> possible = EffectParameterNames(probe);
  std::string options;
  if (colon != std::string::npos) {
    std::size_t begin = colon + 1;
    while (true) {
      const std::size_t end = specification.find(',', begin);
      const std::string item = specification.substr(begin, end - begin);
      const auto equals = item.find('=');
      const std::string key = item.substr(0, equals);
      if (std::find(possible.begin(), possible.end(), key) == possible.end()) {
        options += (options.empty() ? "" : ",") + item;
      } else {
        double value = 0.0;
        if (ParseNumber(item.substr(equals + 1), &value) != NumberParse::kOk) {
          throw std::invalid_argument("effect '" + specification + "': '" + item +
                                      "' is not of the form PARAMETER=NUMBER");
        }
        for (const auto& [given, unused] : hidden.values) {
          if (given == key) {
            throw std::invalid_argument("effect '" + specification + "' sets " + key + " twice");
          }
        }
        hidden.values.emplace_back(key, value);
      }
      if (end == std::string::npos) break;
      begin = end + 1;
    }
  }
  hidden.effect = ParseEffect(options.empty() ? name : name + ":" + options);
  const std::vector<std::string> names = EffectParameterNames(hidden.effect);
  for (const auto& [key, value] : hidden.values) {
    if (std::find(names.begin(), names.end(), key) == names.end()) {
      throw std::invalid_argument("effect '" + specification + "': " + key +
                                  " is not a parameter of " + EffectSpecification(hidden.effect) +
                                  " (its parameters: " + JoinText(names, ", ") + ")");
    }
  }
  return hidden;
}

ParameterizedModel WithHiddenEffects(const ParameterizedModel& base,
                                     const std::vector<HiddenEffect>& hidden,
                                     const MotionSizes& sizes) {
  std::vector<Effect> effects;
  for (const HiddenEffect& item : hidden) effects.push_back(item.effect);
  ParameterizedModel result = WithEffectDefaults(base, effects, sizes);
  const std::vector<std::string> names = result.model.ParameterNames();
  for (const HiddenEffect& item : hidden) {
    for (const auto& [key, value] : item.values) {
      const auto at = std::find(names.begin(), names.end(), key);
      result.params[at - names.begin()] = value;
    }
  }
  RequireSized(result);
  result.model.Layout(DataScale{}).ValidateValues(result.params);
  return result;
}

void CheckSyntheticColumns(const std::vector<std::string>& columns) {
  for (const std::string& column : columns) {
    if (column != "time" && column != "position" && column != "temperature" && column != "load" &&
        column != "acceleration") {
      throw std::invalid_argument("unknown column '" + column +
                                  "' (expected time, position, temperature, load or acceleration)");
    }
  }
}

SyntheticMotion::Kind ParseMotionKind(const std::string& name) {
  if (name == "sweep") return SyntheticMotion::Kind::kSweep;
  if (name == "sinusoid") return SyntheticMotion::Kind::kSinusoid;
  if (name == "segments") return SyntheticMotion::Kind::kSegments;
  if (name == "reversals") return SyntheticMotion::Kind::kReversals;
  throw std::invalid_argument("unknown motion '" + name +
                              "' (expected sweep, sinusoid, segments or reversals)");
}

Measurements GenerateMeasurements(const ParameterizedModel& truth, const SyntheticMotion& motion,
                                  double noise_sd, std::uint64_t seed) {
  Validate(motion);
  if (!(noise_sd >= 0.0 && std::isfinite(noise_sd))) {
    std::ostringstream message;
    message << "noise standard deviation must be finite and >= 0, while " << noise_sd
            << " was given";
    throw std::invalid_argument(message.str());
  }
  std::vector<std::string> columns = motion.columns;
  for (const std::string& needed : truth.model.RequiredColumns()) {
    // "acceleration|time": the log gives time, from which acceleration is differentiated.
    const std::size_t bar = needed.rfind('|');
    columns.push_back(bar == std::string::npos ? needed : needed.substr(bar + 1));
  }
  const auto wants = [&columns](const char* name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };

  const Motion trace = Trace(motion);
  const std::size_t total = trace.speed.size();
  const std::size_t pass_length = total / PassesOf(motion);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Measurements data;
  data.source = "synthetic";
  FrictionState<double> state;
  double position = motion.start_position;
  for (std::size_t index = 0; index < total; ++index) {
    FrictionSample sample;
    sample.speed = trace.speed[index];
    sample.acceleration = trace.acceleration[index];
    sample.time = index * motion.sample_time;
    const double progress = total > 1 ? static_cast<double>(index) / (total - 1) : 0.0;
    sample.temperature =
        motion.temperature_start + (motion.temperature_end - motion.temperature_start) * progress;
    sample.load = motion.loads[index / pass_length / motion.repeats];
    sample.position = position;
    position += sample.speed * motion.sample_time;
    const double torque =
        truth.model.Torque(truth.params.data(), sample, &state) + noise_sd * noise(rng);
    if (sample.speed == 0.0) continue;
    data.speed.push_back(sample.speed);
    data.torque.push_back(torque);
    data.line.push_back(0);
    if (wants("time")) data.signals["time"].push_back(sample.time);
    if (wants("position")) data.signals["position"].push_back(sample.position);
    if (wants("temperature")) data.signals["temperature"].push_back(sample.temperature);
    if (wants("load")) data.signals["load"].push_back(sample.load);
    if (wants("acceleration")) data.signals["acceleration"].push_back(sample.acceleration);
  }
  return data;
}

}  // namespace frictune
