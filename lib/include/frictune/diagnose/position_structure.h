#pragma once

#include <cstdint>
#include <vector>

namespace frictune {

// Whether residuals are periodic in position: the strongest peak of their periodogram in
// position (identify/position_period.h) and a permutation test of it. The test statistic
// is the share of the binned residual variance the peak sinusoid explains; its null
// distribution is that of the same statistic with the residuals shuffled across rows,
// which keeps their distribution and breaks any tie to position. The p-value,
// (1 + #{shuffled >= observed}) / (1 + shuffles), accounts for the search over every
// period (the maximum of the periodogram is what is compared), where a textbook test of
// one pre-chosen period would not. Shuffling stops early once the p-value cannot fall
// below `stop_above` (Besag and Clifford's sequential rule), so a residual without
// structure costs few shuffles.
struct PositionStructure {
  double period = 0.0;     // [rad]; 0 when there is no usable position range
  double amplitude = 0.0;  // [N*m]
  double explained = 0.0;
  double p_value = 1.0;
  int shuffles = 0;        // shuffles made
};

PositionStructure TestPositionPeriodicity(const std::vector<double>& positions,
                                          const std::vector<double>& residuals, int shuffles,
                                          double stop_above, std::uint64_t seed);

}  // namespace frictune
