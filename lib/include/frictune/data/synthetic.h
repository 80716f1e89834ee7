#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/friction/stribeck.h"

namespace frictune {

// Speeds of a constant-speed sweep from a text specification:
//   "log:MIN:MAX:N"  N log-spaced magnitudes in [MIN, MAX] and their negatives (2N speeds)
//   "lin:MIN:MAX:N"  the same, linearly spaced
//   "v1,v2,..."      the listed speeds [rad/s], none zero
// Returned in increasing order. Throws std::invalid_argument for a bad specification.
std::vector<double> ParseSpeedSweep(const std::string& specification);

// Synthetic constant-speed measurements: torque = T_f(params, speed) + N(0, noise_sd^2),
// eq. (25), with a seeded Gaussian noise. noise_sd [N*m] >= 0.
Measurements GenerateStribeckSweep(const StribeckParameters& params,
                                   const std::vector<double>& speeds, double noise_sd,
                                   std::uint64_t seed);

}  // namespace frictune
