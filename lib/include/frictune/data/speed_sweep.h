#pragma once

#include <string>
#include <vector>

namespace frictune {

// Speeds of a constant-speed sweep from a text specification:
//   "log:MIN:MAX:N"  N log-spaced magnitudes in [MIN, MAX] and their negatives (2N speeds)
//   "lin:MIN:MAX:N"  the same, linearly spaced
//   "v1,v2,..."      the listed speeds [rad/s], none zero
// Returned in increasing order. Throws std::invalid_argument for a bad specification.
std::vector<double> ParseSpeedSweep(const std::string& specification);

}  // namespace frictune
