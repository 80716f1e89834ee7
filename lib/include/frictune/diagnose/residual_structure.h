#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/diagnose/binned_structure.h"

namespace frictune {

// How residual structure is tested.
struct StructureOptions {
  // Family-wise significance level over all tests of one residual: each test is held to
  // alpha / (number of tests), Bonferroni's bound, so a model that fits shows structure
  // somewhere with probability at most alpha.
  double alpha = 0.01;
  int bins = 12;             // binned means per signal (per branch for speed), >= 2
  int shuffles = 999;        // of the position periodogram's permutation test, >= 1
  std::uint64_t seed = 1;    // of the shuffles

  // Throws std::invalid_argument naming a bad setting and its value.
  void Validate() const;
};

// The outcome of one test of the residuals against one signal.
struct SignalStructure {
  // "speed_pos", "speed_neg" (|speed| on each branch, log axis), "position",
  // "position_period" (periodogram), "time_order" (Ljung-Box), or a column's name
  // (temperature, load, acceleration, time, any other numeric column).
  std::string key;
  std::string signal;   // in words, e.g. "speed (positive branch)"
  std::string unit;     // of the signal, e.g. "rad/s"
  std::string test;     // e.g. "F test of 12 binned means"
  double statistic = 0.0;
  double p_value = 1.0;
  bool significant = false;
  std::string where;    // the bias in words and numbers, when significant
  BinnedStructure binned;  // the binned means (none for time_order, position_period)
  double period = 0.0, amplitude = 0.0;  // position_period only [rad], [N*m]
  double lag1 = 0.0;                     // time_order only
};

struct ResidualStructure {
  std::vector<SignalStructure> signals;
  double alpha_per_test = 0.0;
  bool Any() const;
  // The significant tests' `where`, one each.
  std::vector<std::string> Where() const;
  const SignalStructure* Find(const std::string& key) const;
};

// Tests `residuals` (one per row of `data`) against every signal `data` holds: speed on
// each branch (binned on a log axis, so the bias near zero speed shows), position (binned,
// and its periodogram), time order (Ljung-Box, only with a `time` column: a row order
// alone is not known to be the time order), and every other column binned. Throws
// std::invalid_argument when the sizes differ.
ResidualStructure AnalyseResiduals(const Measurements& data, const std::vector<double>& residuals,
                                   const StructureOptions& options);

// "+0.21" style numbers for messages: 3 significant digits.
std::string FormatNumber(double value, bool sign = false);

}  // namespace frictune
