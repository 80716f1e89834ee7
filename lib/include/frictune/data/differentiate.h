#pragma once

#include <vector>

namespace frictune {

// The derivative of `values` sampled at increasing `times`, by a Savitzky-Golay
// smoothing differentiator: at each sample, the slope of the least-squares quadratic
// through the `half_window` samples either side (fewer at the ends). Unlike a plain
// difference it does not amplify measurement noise by 1/dt. Needs at least 3 samples and
// strictly increasing times; throws std::invalid_argument otherwise.
std::vector<double> SmoothDerivative(const std::vector<double>& times,
                                     const std::vector<double>& values, int half_window = 5);

}  // namespace frictune
