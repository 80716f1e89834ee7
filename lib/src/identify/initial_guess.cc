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

std::vector<double> ClampToBounds(const std::vector<double>& start, const ParameterBounds& bounds) {
  std::vector<double> clamped(start.size());
  for (std::size_t i = 0; i < start.size(); ++i) {
    clamped[i] = std::clamp(start[i], bounds.lower[i], bounds.upper[i]);
  }
  return clamped;
}

std::vector<double> DataDerivedGuess(const FrictionModel& model, const ModelData& data,
                                     const ParameterBounds& bounds) {
  std::vector<double> guess = model.Layout(DataScale{}).InitialPoint(bounds);
  std::vector<std::pair<double, double>> rows[2];
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data.samples[i].speed;
    if (v > 0.0) {
      rows[0].emplace_back(v, data.torque[i]);
    } else {
      rows[1].emplace_back(-v, -data.torque[i]);
    }
  }
  for (int b = 0; b < 2; ++b) {
    if (!rows[b].empty()) GuessBranch(rows[b], guess.data() + StribeckParameters::kPerBranch * b);
  }
  return ClampToBounds(guess, bounds);
}

}  // namespace frictune
