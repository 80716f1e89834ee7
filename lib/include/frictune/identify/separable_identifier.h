#pragma once

#include "frictune/identify/identifier.h"

namespace frictune {

// The exact global least-squares fit of the base asymmetric Stribeck model.
//
// For a fixed Stribeck speed vs the model of one branch, eq. (25) in the sign convention
// of stribeck.h, with v and T as magnitudes in the branch's direction, is linear in the
// other three parameters:
//   |T| = Fc (1 - g) + Fs g + sigma |v|,   g = exp(-(v / vs)^2),
// and the two branches share no parameter. So J_e (eq. 29) splits into one problem per
// branch, and each is a variable-projection problem: for every vs the best (Fc, Fs,
// sigma) inside their box is a bounded linear least-squares problem, solved exactly
// (every active set of the three variables is tried; the problem is convex, so the best
// feasible one is the optimum). The profile J_e(vs) is scanned at `scan_points`
// log-spaced speeds across the vs bounds, and every local minimum of the scan is refined
// by Brent's method; the best is the branch's optimum.
//
// Applies to: the base model of eq. (25) with the exponent 2, plain least squares J_e
// (no robust loss, no weights) and box bounds. It does not apply to robust losses or to
// models with further effects; use ceres (e.g. separable+ceres with a loss) there. It is
// global up to the scan: a minimum of the profile narrower than two scan steps (about
// 7 % in vs by default) could be missed.
class SeparableIdentifier : public Identifier {
 public:
  struct Options {
    int scan_points = 256;        // log-spaced Stribeck speeds per branch, >= 3
    int brent_iterations = 100;   // per refined minimum, >= 1
  };

  // Throws std::invalid_argument naming the bad setting and its value.
  explicit SeparableIdentifier(Options options);
  std::string Name() const override { return "separable"; }
  // The start point is not used: the solver is global.
  Fit Identify(const IdentifyProblem& problem) const override;

 private:
  Options options_;
};

}  // namespace frictune
