#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/friction/model_json.h"

namespace frictune {

// How a synthetic joint moves and what its log records.
struct SyntheticMotion {
  enum class Kind {
    kSweep,      // constant-speed runs, each speed held for samples_per_speed samples
    kSinusoid,   // v(t) = peak_speed sin(2 pi frequency t)
    kSegments,   // the sweep's speeds in turn, joined by linear ramps of ramp_time
    kReversals,  // a slow triangle wave in speed between -peak_speed and +peak_speed
  };
  Kind kind = Kind::kSweep;
  std::vector<double> speeds;     // kSweep, kSegments [rad/s], none zero
  int samples_per_speed = 1;      // kSweep, kSegments, >= 1
  double sample_time = 1e-3;      // between samples [s], > 0
  double duration = 10.0;         // kSinusoid, kReversals [s], > 0
  double peak_speed = 1.0;        // kSinusoid, kReversals [rad/s], > 0
  double frequency = 0.5;         // kSinusoid, kReversals [Hz], > 0
  double ramp_time = 0.05;        // kSegments [s], >= 0
  double start_position = 0.0;    // [rad]
  // A temperature that rises linearly from the first sample to the last [degC].
  double temperature_start = 25.0, temperature_end = 25.0;
  // Payloads [kg]: the whole motion is repeated once per payload, in order.
  std::vector<double> loads = {0.0};
  // Columns written beside speed and torque: any of time, position, temperature, load,
  // acceleration. The columns the model's effects need are always written.
  std::vector<std::string> columns;
};

// Synthetic measurements of `truth` along `motion`: torque = the model's friction at each
// sample (LuGre's state carried along the samples) plus N(0, noise_sd^2), seeded. Rows
// with zero speed are left out, as the CSV reader drops them. Throws
// std::invalid_argument naming a bad motion setting or column.
Measurements GenerateMeasurements(const ParameterizedModel& truth, const SyntheticMotion& motion,
                                  double noise_sd, std::uint64_t seed);

// "sweep", "sinusoid", "segments", "reversals" and back; throws std::invalid_argument.
SyntheticMotion::Kind ParseMotionKind(const std::string& name);

}  // namespace frictune
