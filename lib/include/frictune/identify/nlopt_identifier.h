#pragma once

#include <cstdint>
#include <string>

#include "frictune/identify/identifier.h"

namespace frictune {

// Minimises J_e of eq. (29) over the search box with any NLopt algorithm, named as NLopt
// names it: local derivative-free (LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, ...), local
// gradient-based (LD_LBFGS, LD_SLSQP, ...; the gradient comes from automatic
// differentiation), global (GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, ...) and the multistart
// and augmented-Lagrangian ones (G_MLSL_LDS, AUGLAG, ...) that run `local_algorithm`
// inside. The Stribeck speeds are searched as log(vs), as the GA does, so that the
// global algorithms sample decades evenly; only the parameters of branches with data
// are variables. Local algorithms start from the problem's start point, or from
// DataDerivedGuess when there is none.
class NloptIdentifier : public Identifier {
 public:
  struct Options {
    std::string algorithm = "LN_BOBYQA";
    std::string local_algorithm = "LN_BOBYQA";  // for G_MLSL*, AUGLAG*
    std::int64_t max_evaluations = 20000;       // budget of cost evaluations, >= 1
    // Tolerances of the local algorithms (LN_*, LD_*, and the local one of G_MLSL* and
    // AUGLAG*); a global algorithm runs until its budget.
    double relative_x_tolerance = 1e-10;        // xtol_rel, >= 0
    double relative_f_tolerance = 1e-15;        // ftol_rel, >= 0
    double max_seconds = 0.0;                   // wall-time budget, 0 = none
    std::uint64_t seed = 1;                     // for the stochastic algorithms
  };

  // Throws std::invalid_argument for an unknown algorithm name or a bad setting.
  explicit NloptIdentifier(Options options);
  std::string Name() const override { return "nlopt:" + options_.algorithm; }
  Fit Identify(const IdentifyProblem& problem) const override;

  const Options& options() const { return options_; }

 private:
  Options options_;
};

// True when `name` is an NLopt algorithm name such as "LN_BOBYQA".
bool IsNloptAlgorithm(const std::string& name);

}  // namespace frictune
