#include "frictune/identify/position_period.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <unsupported/Eigen/FFT>

namespace frictune {
namespace {

constexpr int kBins = 2048;
constexpr int kPadding = 4;  // zero padding, for a finer period grid

}  // namespace

PositionPeriodogram FindPositionPeriod(const std::vector<double>& positions,
                                       const std::vector<double>& values) {
  PositionPeriodogram result;
  if (positions.size() < 16 || positions.size() != values.size()) return result;
  const auto [low, high] = std::minmax_element(positions.begin(), positions.end());
  const double span = *high - *low;
  if (!(span > 0.0)) return result;
  const double width = span / kBins;
  std::vector<double> sum(kBins, 0.0), count(kBins, 0.0);
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const int bin = std::min(kBins - 1, static_cast<int>((positions[i] - *low) / width));
    sum[bin] += values[i] - mean;
    count[bin] += 1.0;
  }
  std::vector<double> binned(kBins * kPadding, 0.0);
  int filled = 0;
  double sum_b = 0.0, sum_bb = 0.0, sum_m = 0.0, sum_bm = 0.0;
  for (int b = 0; b < kBins; ++b) {
    if (count[b] == 0.0) continue;
    binned[b] = sum[b] / count[b];
    ++filled;
    sum_b += b;
    sum_bb += static_cast<double>(b) * b;
    sum_m += binned[b];
    sum_bm += b * binned[b];
  }
  if (filled < 16) return result;
  // The binned means less their straight line in position: a trend (a torque that grows
  // along the travel, or inertia on a sinusoid, where acceleration is proportional to
  // position) is no ripple, and its leakage would hide the ripple's peak.
  const double slope = (filled * sum_bm - sum_b * sum_m) / (filled * sum_bb - sum_b * sum_b);
  const double intercept = (sum_m - slope * sum_b) / filled;
  double variance = 0.0;
  for (int b = 0; b < kBins; ++b) {
    if (count[b] == 0.0) continue;
    binned[b] -= intercept + slope * b;
    variance += binned[b] * binned[b];
  }
  if (!(variance > 0.0)) return result;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, binned);
  const int n = kBins * kPadding;
  // Index k is the period n / k bins: from half the span (k = 2 kPadding) to 4 bins.
  int best = -1;
  double best_power = 0.0;
  for (int k = 2 * kPadding; k + 1 < n / 4; ++k) {
    const double power = std::norm(spectrum[k]);
    if (power > best_power) {
      best_power = power;
      best = k;
    }
  }
  if (best < 0) return result;
  // Parabolic interpolation of the peak on the log power.
  double offset = 0.0;
  const double a = std::log(std::norm(spectrum[best - 1]) + 1e-300);
  const double b = std::log(best_power + 1e-300);
  const double c = std::log(std::norm(spectrum[best + 1]) + 1e-300);
  if (a - 2.0 * b + c < 0.0) offset = 0.5 * (a - c) / (a - 2.0 * b + c);
  const double frequency = (best + offset) / (n * width);  // cycles per radian
  result.period = 1.0 / frequency;
  // The amplitude of a sinusoid whose binned samples fill `filled` bins.
  result.amplitude = 2.0 * std::sqrt(best_power) / filled;
  result.explained = std::min(1.0, 0.5 * result.amplitude * result.amplitude * filled / variance);
  return result;
}

}  // namespace frictune
