#pragma once

#include <string>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/friction_model.h"
#include "frictune/friction/synthetic.h"

namespace frictune::testing {

// A file of the source tree, e.g. SourcePath("data/example_sweep.csv").
inline std::string SourcePath(const std::string& relative) {
  return std::string(FRICTUNE_SOURCE_DIR) + "/" + relative;
}

// The benchmark sweep of the paper's Table 2 (100 samples, noise sd 0.02 N*m), kept in
// data/ with its known optimum.
inline std::string Table2SweepPath() { return SourcePath("data/table2_n100.csv"); }

// The base model of eq. (25) at one speed.
inline double BaseTorque(const double* x, double speed) {
  FrictionSample sample;
  sample.speed = speed;
  return FrictionModel().Torque(x, sample);
}

// A synthetic constant-speed sweep of the base model: one row per speed of `speeds`
// (ParseSpeedSweep's form) with seeded Gaussian torque noise of sd `noise` [N*m].
inline Measurements StribeckSweep(const StribeckParameters& params, const std::string& speeds,
                                  double noise, std::uint64_t seed) {
  ParameterizedModel truth;
  truth.params.assign(params.values.begin(), params.values.end());
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep(speeds);
  return GenerateMeasurements(truth, motion, noise, seed);
}

// True in the AddressSanitizer + UndefinedBehaviorSanitizer build, where numerical code
// runs a hundred times slower. Statistical tests of full-length optimiser runs skip there:
// the optimised build runs them, and shorter runs of the same code cover memory safety.
constexpr bool kSanitized =
#ifdef FRICTUNE_SANITIZED
    true;
#else
    false;
#endif

}  // namespace frictune::testing
