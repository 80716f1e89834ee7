#include "frictune/diagnose/lugre_start.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frictune/diagnose/model_score.h"
#include "frictune/diagnose/residual_structure.h"
#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/separable_identifier.h"

namespace frictune {
namespace {

// Rows the searches run on; the refinement on every row is the caller's.
constexpr std::size_t kSearchRows = 3000;
constexpr std::size_t kBlocks = 10;
// Travel since a reversal, in units of |torque| / sigma0, after which a row counts as settled.
constexpr double kSettledTravel[] = {kBristlesSettle, 2.0 * kBristlesSettle};

ModelData Rows(const ModelData& data, const std::vector<std::size_t>& rows) {
  ModelData result = data;
  result.samples.clear();
  result.torque.clear();
  for (std::size_t i : rows) {
    result.samples.push_back(data.samples[i]);
    result.torque.push_back(data.torque[i]);
  }
  return result;
}

// All rows, or 10 contiguous blocks spread evenly along the log, kSearchRows in all.
std::vector<std::size_t> SearchRows(std::size_t n) {
  std::vector<std::size_t> rows;
  if (n <= kSearchRows) {
    for (std::size_t i = 0; i < n; ++i) rows.push_back(i);
    return rows;
  }
  const std::size_t length = kSearchRows / kBlocks;
  for (std::size_t b = 0; b < kBlocks; ++b) {
    const std::size_t first = b * (n - length) / (kBlocks - 1);
    for (std::size_t i = first; i < first + length; ++i) rows.push_back(i);
  }
  return rows;
}

// Every k-th of `rows`, at most kSearchRows.
std::vector<std::size_t> Thinned(const std::vector<std::size_t>& rows) {
  const std::size_t stride = (rows.size() + kSearchRows - 1) / kSearchRows;
  std::vector<std::size_t> result;
  for (std::size_t i = 0; i < rows.size(); i += std::max<std::size_t>(stride, 1)) result.push_back(rows[i]);
  return result;
}

}  // namespace

ReversalTravel TravelSinceReversal(const ModelData& data) {
  ReversalTravel result;
  result.travel.resize(data.size());
  result.since.resize(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    const FrictionSample& s = data.samples[i];
    const bool reversed = i == 0 || (s.speed > 0.0) != (data.samples[i - 1].speed > 0.0) ||
                          !(s.time > data.samples[i - 1].time);
    result.travel[i] = reversed ? 0.0 : result.travel[i - 1] + std::abs(s.speed) * (s.time - data.samples[i - 1].time);
    result.since[i] = reversed ? i : result.since[i - 1];
  }
  return result;
}

LugreStart FindLugreStart(const ModelData& data, const FrictionModel& model, const DataScale& scale,
                          const ParameterBounds& bounds, const Fit& static_fit, int stiffness_starts) {
  const int s0 = model.OffsetOf(EffectKind::kLugre);
  if (s0 < 0) throw std::invalid_argument("FindLugreStart: the model has no lugre effect");
  if (stiffness_starts < 1) {
    throw std::invalid_argument("stiffness_starts must be >= 1, while " + std::to_string(stiffness_starts) +
                                " was given");
  }
  const ModelData search = data.size() <= kSearchRows ? data : Rows(data, SearchRows(data.size()));
  const CeresIdentifier ceres(CeresIdentifier::Options{});
  // The static fit stands until a start fits better (a fit of non-finite cost never does).
  const std::vector<double> seeded = SeededStart(model, scale, bounds, static_fit);
  LugreStart best{seeded, "the fit without lugre", search.size()};
  double best_cost = std::numeric_limits<double>::infinity();
  const auto try_start = [&](std::vector<double> start, const std::string& method) {
    IdentifyProblem problem;
    problem.data = &search;
    problem.model = model;
    problem.bounds = bounds;
    problem.start = &start;
    Fit fit = ceres.Identify(problem);
    if (fit.cost < best_cost) {
      best_cost = fit.cost;
      best.params = std::move(fit.params);
      best.method = method;
    }
  };

  // 1. The stiffness, from the static fit.
  const double low = bounds.lower[s0], high = bounds.upper[s0];
  for (int j = 0; j < stiffness_starts; ++j) {
    std::vector<double> start = seeded;
    start[s0] = low * std::pow(high / low, (j + 0.5) / stiffness_starts);
    start[s0 + 1] = 0.0;  // the damping's effect is small beside the stiffness's; it grows from 0
    try_start(start, "sigma0 from " + FormatNumber(start[s0]));
  }

  // 2. The Stribeck curve, from the rows where the bristles have settled.
  const double stiffness = best.params[s0];
  const SeparableIdentifier separable(SeparableIdentifier::Options{});
  const ReversalTravel travel = TravelSinceReversal(data);
  for (double k : kSettledTravel) {
    std::vector<std::size_t> settled;
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (travel.travel[i] > k * std::abs(data.torque[i]) / stiffness) settled.push_back(i);
    }
    const ModelData rows = Rows(data, Thinned(settled));
    IdentifyProblem problem;
    problem.data = &rows;
    problem.model = static_fit.model;
    problem.bounds = static_fit.bounds;
    Fit curve;
    try {
      curve = separable.Identify(problem);
    } catch (const std::invalid_argument&) {
      continue;  // too few settled rows or speeds on a branch to fit the curve there
    }
    std::vector<double> start = SeededStart(model, scale, bounds, curve);
    start[s0] = stiffness;
    start[s0 + 1] = 0.0;
    try_start(start, "the curve of the rows settled after a travel of " + FormatNumber(k) + " |torque| / sigma0");
  }
  return best;
}

}  // namespace frictune
