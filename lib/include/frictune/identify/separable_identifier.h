#pragma once

#include "frictune/identify/identifier.h"

namespace frictune {

// The exact global least-squares fit of a friction model by variable projection.
//
// Most parameters enter the torque linearly once a few non-linear ones are fixed: for the
// base model of eq. (25), with v and T as magnitudes in the branch's direction,
//   |T| = Fc (1 - g) + Fs g + sigma |v|,   g = exp(-(|v| / vs)^2),
// is linear in (Fc, Fs, sigma) for a fixed vs; likewise an effect's coefficients (the
// quadratic drag, the ripple amplitudes, the temperature and load coefficients, the
// inertia) once the Stribeck speeds, the exponent and the ripple period are fixed
// (ParameterSpec::linear). For fixed non-linear parameters the best linear ones inside
// their box are a bounded linear least-squares problem, solved exactly
// (bounded_least_squares.h). The profile, J_e as a function of the non-linear parameters
// alone, is then minimised globally:
//   - one non-linear parameter (a branch of the base model): a scan of `scan_points`
//     values across its box (log-spaced for a Stribeck speed) and Brent's method on every
//     local minimum of the scan;
//   - several: a grid of about `scan_points` points over their box; where it has fewer
//     than 8 values to an axis (three or more parameters), from its best point sweeps of
//     line searches, each parameter in turn scanned across its box (32 values) with
//     Brent's method on every local minimum, the others held, until a sweep no longer
//     lowers J_e (4 at most); then NLopt's BOBYQA from the best `polish_starts` grid
//     points and from the line searches' point.
// The two branches are solved apart when no parameter is shared (then J_e is the sum of
// two independent problems); otherwise as one.
//
// Applies to: plain least squares J_e (no robust loss) and box bounds, with any effect
// but LuGre (whose bristle state makes every parameter non-linear: use ga+ceres there).
// It is global up to the scan: a minimum of the profile narrower than two scan steps
// could be missed.
class SeparableIdentifier : public Identifier {
 public:
  struct Options {
    int scan_points = 256;        // profile evaluations of the scan or grid, >= 3
    int brent_iterations = 100;   // per refined minimum, >= 1
    int polish_starts = 4;        // BOBYQA runs from the best grid points (and one more
                                  // from the line searches' point), >= 1
  };

  // Throws std::invalid_argument naming the bad setting and its value.
  explicit SeparableIdentifier(Options options);
  std::string Name() const override { return "separable"; }
  // The start point is not used: the solver is global. Throws std::invalid_argument for a
  // model it does not apply to, saying which method to use instead.
  Fit Identify(const IdentifyProblem& problem) const override;

 private:
  Options options_;
};

// Empty when the separable solver applies to `model`, else the reason and what to use.
std::string SeparableInapplicability(const FrictionModel& model);

}  // namespace frictune
