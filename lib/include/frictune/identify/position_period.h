#pragma once

#include <vector>

namespace frictune {

// The strongest periodic component of `values` against `positions` [rad]: the residual
// of a friction model is binned on a uniform position grid, the binned means less their
// straight line in position, and their periodogram (Eigen's FFT, zero-padded) searched
// for the largest peak among periods from 4 bins to half the span.
struct PositionPeriodogram {
  double period = 0.0;     // [rad]; 0 when there is no usable position range
  double amplitude = 0.0;  // of the sinusoid at that period [unit of values]
  // Share of the binned residual's variance that the peak sinusoid explains, in [0, 1].
  double explained = 0.0;
};
PositionPeriodogram FindPositionPeriod(const std::vector<double>& positions,
                                       const std::vector<double>& values);

}  // namespace frictune
