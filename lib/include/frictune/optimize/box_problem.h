#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace frictune {

// A minimisation problem over a box lower <= x <= upper, not tied to friction: the
// friction identifier and the controller tuner both pose theirs this way.
struct BoxProblem {
  std::vector<double> lower;  // lower bound of each variable
  std::vector<double> upper;  // upper bound of each variable, > lower
  // Cost of a point inside the box. Called from several threads at once, so it must not
  // modify shared state. A non-finite cost counts as the worst possible.
  std::function<double(const double* x)> cost;

  int Dimension() const { return static_cast<int>(lower.size()); }
  // Throws std::invalid_argument naming the first bad bound, or a missing cost.
  void Validate() const;
};

// What a minimiser returns: the best point, its cost, and how it got there.
struct MinimizeResult {
  std::vector<double> x;
  double cost = 0.0;
  std::int64_t evaluations = 0;
  int iterations = 0;                     // generations for the GA
  double seconds = 0.0;                   // wall time
  std::vector<double> best_cost_history;  // best cost after each iteration
  std::string termination;                // why it stopped, in words
};

}  // namespace frictune
