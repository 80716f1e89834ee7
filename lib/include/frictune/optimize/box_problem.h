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
  // Optional: the variables a minimiser moves on a logarithmic scale, ln x_j between
  // ln lower_j and ln upper_j (both bounds then > 0), for one that spans decades; the
  // cost still receives x_j. Empty: every variable on its own scale. GeneticAlgorithm
  // and NloptMinimizer honour it.
  std::vector<bool> log_scale;
  // Cost of a point inside the box. Called from several threads at once, so it must not
  // modify shared state. A non-finite cost counts as the worst possible.
  std::function<double(const double* x)> cost;

  // Optional, for a cost that is a sum of terms over disjoint groups of variables (the
  // two branches of the Stribeck model): block_of[j] is the group of variable j, groups
  // numbered 0, 1, ..., and block_cost(b, x) the term of group b at x, so that
  // cost(x) == block_cost(0, x) + block_cost(1, x) + ... in that order. A minimiser may
  // then re-evaluate only the groups a new point changed. Thread-safe, as `cost`.
  std::vector<int> block_of;
  std::function<double(int block, const double* x)> block_cost;
  // Optional, instead of or beside block_cost, for terms that cost little each: many
  // terms at once, costs[n] = the term of group blocks[n] at points[n] for n < count,
  // the values block_cost would give. A minimiser that evaluates a whole population's new
  // terms together calls it once rather than a term function once a term. Thread-safe,
  // as `cost`.
  std::function<void(int count, const int* blocks, const double* const* points,
                     double* costs)>
      block_costs;

  int Dimension() const { return static_cast<int>(lower.size()); }
  // Number of groups: 1 when the cost is not split.
  int Blocks() const;
  // Throws std::invalid_argument naming the first bad bound, a missing cost, or a
  // grouping that does not cover every variable and group.
  void Validate() const;
};

// The coordinates a minimiser moves for the values `x` of a problem's variables: ln x_j
// for a variable on the log scale (log_scale[j]; empty: none), x_j otherwise.
std::vector<double> ToSearchCoordinates(std::vector<double> x, const std::vector<bool>& log_scale);

// What a minimiser returns: the best point, its cost, and how it got there.
struct MinimizeResult {
  std::vector<double> x;
  double cost = 0.0;
  std::int64_t evaluations = 0;  // cost evaluations, a split cost's terms counted pro rata
  int iterations = 0;                     // generations for the GA
  double seconds = 0.0;                   // wall time
  std::vector<double> best_cost_history;  // best cost after each iteration
  std::string termination;                // why it stopped, in words
};

}  // namespace frictune
