#include "frictune/diagnose/binned_structure.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <boost/math/distributions/fisher_f.hpp>

namespace frictune {

BinnedStructure BinResiduals(const std::vector<double>& values, const std::vector<double>& residuals,
                             int max_bins, bool log_axis) {
  if (values.size() != residuals.size()) {
    throw std::invalid_argument("binning " + std::to_string(residuals.size()) +
                                " residuals against " + std::to_string(values.size()) + " values");
  }
  if (max_bins < 2) throw std::invalid_argument("max_bins must be >= 2, while " + std::to_string(max_bins) + " was given");
  BinnedStructure result;
  const std::size_t n = values.size();
  if (n < 3) return result;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });

  // Equal-count bins whose edges fall between distinct values.
  const double target = static_cast<double>(n) / max_bins;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // [begin, end) in `order`
  std::size_t begin = 0;
  while (begin < n) {
    std::size_t end = std::min(n, begin + static_cast<std::size_t>(std::max(1.0, std::round(target))));
    while (end < n && values[order[end]] == values[order[end - 1]]) ++end;
    // A last sliver joins the bin before it.
    if (n - end < target / 2.0) end = n;
    ranges.emplace_back(begin, end);
    begin = end;
  }
  const int k = static_cast<int>(ranges.size());
  double grand = 0.0;
  for (double r : residuals) grand += r;
  grand /= static_cast<double>(n);
  double between = 0.0, within = 0.0;
  for (const auto& [b, e] : ranges) {
    ResidualBin bin;
    bin.count = static_cast<int>(e - b);
    bin.low = values[order[b]];
    bin.high = values[order[e - 1]];
    double sum = 0.0, center = 0.0;
    for (std::size_t j = b; j < e; ++j) {
      sum += residuals[order[j]];
      center += log_axis ? std::log(std::abs(values[order[j]])) : values[order[j]];
    }
    bin.mean = sum / bin.count;
    center /= bin.count;
    bin.center = log_axis ? std::copysign(std::exp(center), bin.low) : center;
    for (std::size_t j = b; j < e; ++j) within += std::pow(residuals[order[j]] - bin.mean, 2);
    between += bin.count * std::pow(bin.mean - grand, 2);
    result.bins.push_back(bin);
  }
  result.between_df = k - 1;
  result.within_df = static_cast<int>(n) - k;
  if (between + within > 0.0) result.explained = between / (between + within);
  if (k < 2 || result.within_df < 1 || !(within > 0.0)) return result;
  const double pooled_sd = std::sqrt(within / result.within_df);
  for (ResidualBin& bin : result.bins) bin.t = bin.mean * std::sqrt(double(bin.count)) / pooled_sd;
  result.f_statistic = (between / result.between_df) / (within / result.within_df);
  const boost::math::fisher_f distribution(result.between_df, result.within_df);
  result.p_value = boost::math::cdf(boost::math::complement(distribution, result.f_statistic));
  return result;
}

BiasRegion LargestBias(const BinnedStructure& structure) {
  BiasRegion region;
  const auto& bins = structure.bins;
  if (bins.empty()) return region;
  std::size_t peak = 0;
  for (std::size_t b = 1; b < bins.size(); ++b) {
    if (std::abs(bins[b].t) > std::abs(bins[peak].t)) peak = b;
  }
  const auto joins = [&](std::size_t b) {
    return std::abs(bins[b].t) >= 2.0 && (bins[b].mean > 0.0) == (bins[peak].mean > 0.0);
  };
  std::size_t first = peak, last = peak;
  while (first > 0 && joins(first - 1)) --first;
  while (last + 1 < bins.size() && joins(last + 1)) ++last;
  double sum = 0.0;
  for (std::size_t b = first; b <= last; ++b) {
    sum += bins[b].mean * bins[b].count;
    region.count += bins[b].count;
  }
  region.mean = sum / region.count;
  region.low = bins[first].low;
  region.high = bins[last].high;
  return region;
}

}  // namespace frictune
