#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "frictune/optimize/box_problem.h"

namespace frictune {

// Minimises a BoxProblem with any NLopt algorithm, named as NLopt names it: local
// derivative-free (LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, ...), local gradient-based
// (LD_LBFGS, LD_SLSQP, ...; they need the gradient callback), global (GN_DIRECT_L,
// GN_CRS2_LM, GN_ISRES, ...) and the multistart and augmented-Lagrangian ones
// (G_MLSL_LDS, AUGLAG, ...) that run `local_algorithm` inside. The cost is evaluated on
// the calling thread, one point at a time. An exception thrown by the cost or gradient is
// caught inside NLopt's C callback, stops the run and is rethrown from Minimize; it never
// unwinds through NLopt. A non-finite cost reaches NLopt as +infinity, the worst. NLopt
// moves a variable on the log scale (BoxProblem::log_scale) as ln x; the cost, the
// gradient, the start and the result are in x.
class NloptMinimizer {
 public:
  struct Options {
    std::string algorithm = "LN_BOBYQA";
    std::string local_algorithm = "LN_BOBYQA";  // for G_MLSL*, AUGLAG*
    std::int64_t max_evaluations = 20000;       // budget of cost evaluations, in [1, 2e9]
    // Tolerances of the local algorithms (LN_*, LD_*, and the local one of G_MLSL* and
    // AUGLAG*); a global algorithm stalling for a while is no sign of an optimum, so it
    // runs until its budget.
    double relative_x_tolerance = 1e-10;        // xtol_rel, >= 0
    double relative_f_tolerance = 1e-15;        // ftol_rel, >= 0
    double max_seconds = 0.0;                   // wall-time budget, 0 = none
    std::uint64_t seed = 1;                     // for the stochastic algorithms
    // Called every progress_interval evaluations with the count so far and the best cost.
    std::function<void(std::int64_t evaluations, double best_cost)> progress;
    int progress_interval = 100;                // >= 1
  };

  // The cost at x, with its gradient with respect to x written to gradient[0 .. n-1].
  using CostAndGradient = std::function<double(const double* x, double* gradient)>;

  // What NLopt returned, beside the common result.
  struct Result : MinimizeResult {
    bool failed = false;  // NLopt reported a failure (FAILURE, ROUNDOFF_LIMITED, ...)
  };

  // Throws std::invalid_argument for an unknown algorithm name or a bad setting.
  explicit NloptMinimizer(Options options);

  // Starts from `start` (moved into the box); a global algorithm, which samples the box
  // instead, has `start` evaluated first, so its result is never worse than `start`.
  // `gradient` is required by the LD_ algorithms and ignored by the others. Throws
  // std::invalid_argument for a bad problem, a start of the wrong size, a missing
  // gradient, or what NLopt rejects; rethrows what the cost threw.
  Result Minimize(const BoxProblem& problem, std::vector<double> start,
                  const CostAndGradient& gradient = nullptr) const;

  const Options& options() const { return options_; }

  // True when `name` is an NLopt algorithm name such as "LN_BOBYQA".
  static bool IsAlgorithm(const std::string& name);
  // True for the global algorithms (GN_*, GD_*, G_MLSL*), which take no start point.
  static bool IsGlobal(const std::string& name);
  // True for the algorithms that run a local one inside (G_MLSL*, AUGLAG*).
  static bool NeedsLocalAlgorithm(const std::string& name);

 private:
  Options options_;
};

}  // namespace frictune
