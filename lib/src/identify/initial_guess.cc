#include "frictune/identify/initial_guess.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace frictune {
namespace {

double Median(std::vector<double> values) {
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + middle));
}

// Theil-Sen line t = intercept + slope v: the median of pairwise slopes, robust to a few
// outliers where a least-squares line is not.
std::pair<double, double> RobustLine(const std::vector<std::pair<double, double>>& rows) {
  std::vector<double> slopes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t j = i + 1; j < rows.size(); ++j) {
      const double dv = rows[j].first - rows[i].first;
      if (dv != 0.0) slopes.push_back((rows[j].second - rows[i].second) / dv);
    }
  }
  const double slope = slopes.empty() ? 0.0 : Median(slopes);
  std::vector<double> intercepts;
  for (const auto& [v, t] : rows) intercepts.push_back(t - slope * v);
  return {Median(intercepts), slope};
}

// The four parameters of one branch from its rows (|v|, |T| in the branch's direction),
// sorted by speed.
void GuessBranch(std::vector<std::pair<double, double>> rows, double* p) {
  std::sort(rows.begin(), rows.end());
  const double top_speed = rows.back().first;
  std::vector<std::pair<double, double>> fast;
  for (const auto& row : rows) {
    if (row.first >= 0.5 * top_speed) fast.push_back(row);
  }
  if (fast.size() < 2) fast.assign(rows.end() - std::min<std::size_t>(2, rows.size()), rows.end());
  const auto [coulomb, viscous] = RobustLine(fast);
  p[0] = coulomb;
  p[3] = viscous;
  const double slowest = rows.front().first;
  const double start_excess = rows.front().second - coulomb - viscous * slowest;
  p[1] = coulomb + start_excess;
  p[2] = std::sqrt(slowest * top_speed);
  for (const auto& [v, t] : rows) {
    const double excess = t - coulomb - viscous * v;
    if (std::abs(excess) < std::abs(start_excess) / std::exp(1.0)) {
      p[2] = v;
      break;
    }
  }
}

}  // namespace

StribeckParameters ClampToBounds(const StribeckParameters& start, const StribeckBounds& bounds) {
  StribeckParameters clamped;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    clamped[i] = std::clamp(start[i], bounds.lower[i], bounds.upper[i]);
  }
  return clamped;
}

StribeckParameters DataDerivedGuess(const Measurements& data, const StribeckBounds& bounds) {
  StribeckParameters guess;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    guess[i] = 0.5 * (bounds.lower[i] + bounds.upper[i]);
  }
  std::vector<std::pair<double, double>> positive, negative;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data.speed[i] > 0.0) {
      positive.emplace_back(data.speed[i], data.torque[i]);
    } else {
      negative.emplace_back(-data.speed[i], -data.torque[i]);
    }
  }
  if (!positive.empty()) GuessBranch(positive, guess.data());
  if (!negative.empty()) GuessBranch(negative, guess.data() + 4);
  return ClampToBounds(guess, bounds);
}

}  // namespace frictune
