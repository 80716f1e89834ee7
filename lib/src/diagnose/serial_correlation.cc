#include "frictune/diagnose/serial_correlation.h"

#include <algorithm>

#include <boost/math/distributions/chi_squared.hpp>

namespace frictune {

SerialCorrelation LjungBox(const std::vector<double>& residuals) {
  SerialCorrelation result;
  const std::size_t n = residuals.size();
  if (n < 10) return result;
  double mean = 0.0;
  for (double r : residuals) mean += r;
  mean /= static_cast<double>(n);
  double variance = 0.0;
  for (double r : residuals) variance += (r - mean) * (r - mean);
  if (!(variance > 0.0)) return result;
  result.lags = static_cast<int>(std::min<std::size_t>(20, n / 5));
  for (int k = 1; k <= result.lags; ++k) {
    double sum = 0.0;
    for (std::size_t i = k; i < n; ++i) sum += (residuals[i] - mean) * (residuals[i - k] - mean);
    const double r = sum / variance;
    if (k == 1) result.lag1 = r;
    result.q += r * r / static_cast<double>(n - k);
  }
  result.q *= static_cast<double>(n) * static_cast<double>(n + 2);
  const boost::math::chi_squared distribution(result.lags);
  result.p_value = boost::math::cdf(boost::math::complement(distribution, result.q));
  return result;
}

}  // namespace frictune
