#include "frictune/diagnose/position_structure.h"

#include <algorithm>
#include <random>

#include "frictune/identify/position_period.h"

namespace frictune {

PositionStructure TestPositionPeriodicity(const std::vector<double>& positions,
                                          const std::vector<double>& residuals, int shuffles,
                                          double stop_above, std::uint64_t seed) {
  PositionStructure result;
  const PositionPeriodogram observed = FindPositionPeriod(positions, residuals);
  result.period = observed.period;
  result.amplitude = observed.amplitude;
  result.explained = observed.explained;
  if (observed.period <= 0.0) return result;
  std::mt19937_64 random(seed);
  std::vector<double> shuffled = residuals;
  int exceed = 0;
  for (int s = 0; s < shuffles; ++s) {
    std::shuffle(shuffled.begin(), shuffled.end(), random);
    if (FindPositionPeriod(positions, shuffled).explained >= observed.explained) ++exceed;
    ++result.shuffles;
    if ((1.0 + exceed) / (1.0 + shuffles) > stop_above) break;
  }
  result.p_value = (1.0 + exceed) / (1.0 + result.shuffles);
  return result;
}

}  // namespace frictune
