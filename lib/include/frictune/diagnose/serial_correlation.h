#pragma once

#include <vector>

namespace frictune {

// The Ljung-Box portmanteau test of residuals in time order (Ljung and Box, Biometrika
// 65(2), 1978):
//   Q = N (N + 2) sum_{k=1..h} r_k^2 / (N - k),
// r_k the lag-k autocorrelation. Independent residuals give Q ~ chi^2(h); `p_value` is its
// upper tail. A slow drift, an unmodelled state (LuGre's bristles) or a missing signal
// that changes slowly along the log all correlate neighbouring residuals.
struct SerialCorrelation {
  int lags = 0;               // h
  double q = 0.0;
  double p_value = 1.0;
  double lag1 = 0.0;          // r_1
};

// h = min(20, N / 5); with fewer than 10 residuals or zero variance the test is not made
// (p_value 1).
SerialCorrelation LjungBox(const std::vector<double>& residuals);

}  // namespace frictune
