#pragma once

#include <string>
#include <vector>

namespace frictune {

// One bin of residuals against a signal: its range, its rows and their mean.
struct ResidualBin {
  double low = 0.0, high = 0.0;  // smallest and largest signal value in the bin
  double center = 0.0;           // mean of the signal (geometric on a log axis)
  int count = 0;
  double mean = 0.0;             // mean residual [N*m]
  double t = 0.0;                // mean / (pooled within-bin sd / sqrt(count))
};

// Residuals binned by a signal, and a one-way analysis of variance of the bins:
//   F = [SSB / (k - 1)] / [SSW / (N - k)],
// SSB the between-bin and SSW the within-bin sum of squares of k bins of N rows. Under
// residuals that do not depend on the signal (independent, equal variance) F follows
// Fisher's F(k - 1, N - k); `p_value` is its upper tail.
struct BinnedStructure {
  std::vector<ResidualBin> bins;
  double f_statistic = 0.0;
  double p_value = 1.0;
  int between_df = 0, within_df = 0;
  // Share of the residuals' sum of squares that the bin means explain, SSB / (SSB + SSW).
  double explained = 0.0;
};

// Bins `residuals` by `values` into at most `max_bins` bins of about equal count, rows of
// equal value always in one bin (so a sweep's speeds are never split). With fewer than
// two bins, or no rows left within bins, the test is not made (p_value 1). `log_axis`
// only changes the reported bin centres. Throws std::invalid_argument for arrays of
// different sizes or max_bins < 2.
BinnedStructure BinResiduals(const std::vector<double>& values, const std::vector<double>& residuals,
                             int max_bins, bool log_axis);

// The contiguous run of bins with the largest bias: the bin of largest |t| and its
// neighbours of the same sign with |t| >= 2; the run's rows' mean residual and signal
// range. Empty `bins` give count 0.
struct BiasRegion {
  double low = 0.0, high = 0.0;
  double mean = 0.0;
  int count = 0;
};
BiasRegion LargestBias(const BinnedStructure& structure);

}  // namespace frictune
