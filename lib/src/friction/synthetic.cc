#include "frictune/friction/synthetic.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {
namespace {

struct Motion {
  std::vector<double> speed, acceleration;
};

// Speed and acceleration at every sample of one pass of the motion.
Motion Trace(const SyntheticMotion& m) {
  Motion trace;
  const double dt = m.sample_time;
  switch (m.kind) {
    case SyntheticMotion::Kind::kSweep:
      for (double v : m.speeds) {
        for (int k = 0; k < m.samples_per_speed; ++k) {
          trace.speed.push_back(v);
          trace.acceleration.push_back(0.0);
        }
      }
      break;
    case SyntheticMotion::Kind::kSegments: {
      const int ramp = static_cast<int>(std::lround(m.ramp_time / dt));
      double previous = 0.0;
      for (double v : m.speeds) {
        for (int k = 1; k <= ramp; ++k) {
          trace.speed.push_back(previous + (v - previous) * k / (ramp + 1));
          trace.acceleration.push_back((v - previous) / ((ramp + 1) * dt));
        }
        for (int k = 0; k < m.samples_per_speed; ++k) {
          trace.speed.push_back(v);
          trace.acceleration.push_back(0.0);
        }
        previous = v;
      }
      break;
    }
    case SyntheticMotion::Kind::kSinusoid:
    case SyntheticMotion::Kind::kReversals: {
      const long samples = std::max(1L, std::lround(m.duration / dt));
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
  for (double load : m.loads) RequireAtLeast("load", load, 0.0);
  for (const std::string& column : m.columns) {
    if (column != "time" && column != "position" && column != "temperature" && column != "load" &&
        column != "acceleration") {
      throw std::invalid_argument("unknown column '" + column +
                                  "' (expected time, position, temperature, load or acceleration)");
    }
  }
}

}  // namespace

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

  const Motion pass = Trace(motion);
  const std::size_t total = pass.speed.size() * motion.loads.size();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  Measurements data;
  data.source = "synthetic";
  FrictionState<double> state;
  double position = motion.start_position;
  std::size_t index = 0;
  for (double load : motion.loads) {
    for (std::size_t k = 0; k < pass.speed.size(); ++k, ++index) {
      FrictionSample sample;
      sample.speed = pass.speed[k];
      sample.acceleration = pass.acceleration[k];
      sample.time = index * motion.sample_time;
      const double progress = total > 1 ? static_cast<double>(index) / (total - 1) : 0.0;
      sample.temperature =
          motion.temperature_start + (motion.temperature_end - motion.temperature_start) * progress;
      sample.load = load;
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
  }
  return data;
}

}  // namespace frictune
