#pragma once

// Data with hidden effects for the diagnosis tests: the paper's Table 2 joint (Fc about
// 7 N*m, sigma about 1-2 N*m*s/rad) with effects of sizes a real drive shows, written
// out explicitly here rather than taken from any default.

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"

namespace frictune::testing {

// Table 2 plus `effects` with parameter values by name; every effect parameter must be
// given. A temperature effect is referred to 35 degC.
inline ParameterizedModel Truth(std::vector<Effect> effects, const std::map<std::string, double>& values) {
  for (Effect& e : effects) {
    if (e.kind == EffectKind::kTemperature) e.reference_temperature = 35.0;
  }
  ParameterizedModel truth;
  truth.model = FrictionModel(effects);
  truth.params = PaperTable2Model().params;
  const std::vector<std::string> names = truth.model.ParameterNames();
  for (std::size_t i = truth.params.size(); i < names.size(); ++i) {
    const auto found = values.find(names[i]);
    if (found == values.end()) throw std::invalid_argument("test truth lacks " + names[i]);
    truth.params.push_back(found->second);
  }
  return truth;
}

// The 120-row sweep: 30 log-spaced speeds in [0.02, 5] rad/s per branch, two samples
// each, in an order shuffled by a fixed seed (so that a temperature ramp along the rows
// does not follow the speed), one pass per payload.
inline SyntheticMotion Sweep(std::vector<double> loads = {0.0}, std::vector<std::string> columns = {}) {
  SyntheticMotion motion;
  for (int k = 0; k < 30; ++k) {
    const double v = 0.02 * std::pow(250.0, k / 29.0);
    motion.speeds.push_back(v);
    motion.speeds.push_back(-v);
  }
  std::mt19937_64 order(2024);
  std::shuffle(motion.speeds.begin(), motion.speeds.end(), order);
  motion.samples_per_speed = 2;
  motion.loads = std::move(loads);
  motion.columns = std::move(columns);
  return motion;
}

// A time-ordered log of `kind` with a time column and `columns`.
inline SyntheticMotion TimedLog(SyntheticMotion::Kind kind, double peak_speed, double frequency,
                                double sample_time, double duration, std::vector<std::string> columns) {
  SyntheticMotion motion;
  motion.kind = kind;
  motion.peak_speed = peak_speed;
  motion.frequency = frequency;
  motion.sample_time = sample_time;
  motion.duration = duration;
  motion.columns = std::move(columns);
  return motion;
}

// A time-ordered log: a speed sinusoid of 2 rad/s peak at 0.2 Hz, sampled at 100 Hz for
// `duration` seconds (position sweeps 0 to 3.2 rad), with time and position columns.
inline SyntheticMotion SinusoidLog(double duration = 10.0) {
  return TimedLog(SyntheticMotion::Kind::kSinusoid, 2.0, 0.2, 0.01, duration, {"time", "position"});
}

// A time-ordered log of speed reversals: a triangle wave of 1 rad/s peak at 0.5 Hz (an
// acceleration of 2 rad/s^2 through each zero crossing), sampled at 250 Hz for `duration`
// seconds, with a time column: the motion on which LuGre's presliding and hysteresis show.
inline SyntheticMotion ReversalLog(double duration = 4.0) {
  return TimedLog(SyntheticMotion::Kind::kReversals, 1.0, 0.5, 0.004, duration, {"time"});
}

// Adds `torque(row)` to every row of `data`: a disturbance no library effect models.
template <typename Function>
void AddTorque(Measurements* data, Function torque) {
  for (std::size_t i = 0; i < data->size(); ++i) data->torque[i] += torque(*data, i);
}

}  // namespace frictune::testing
