#pragma once

#include <string>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"
#include "frictune/control/switching_function.h"

namespace frictune {

// Nonsingular terminal sliding mode, eq. (8).
struct NonsingularTerminalSlidingModeSettings {
  double beta = 5.0;             // weight of the surface [rad^(p/q-1) s^(-p/q)], > 0
  int p = 5;                     // odd, 1 < p/q < 2
  int q = 3;                     // odd
  FixedSwitching switching;      // (U + eta) sat(s) with U = 5 rad/s^2, eta = 0.1, Delta = 0.05
};

// Eq. (8) as typeset, s = e' + (1/alpha) e'^(p/q), has no e in it; the paper's next line,
// e' = (-alpha e)^(q/p) on s = 0, and its reference (Feng, Yu and Man 2002) fix the
// surface as
//   s = e + (1/beta) |e'|^(p/q) sgn(e')                                           (8)
//   I = J/(kT i1 eta1) [ x_d'' - (T_G - T_R - T_f)/J
//        - beta (q/p) |e'|^(2-p/q) sgn(e') - (U + eta) sgn(s) ]
// 2 - p/q > 0, so nothing is singular.
// Input: ControllerInput. Output: current [A], s [rad], U [rad/s^2]. State: none.
class NonsingularTerminalSlidingModeController final : public Controller {
 public:
  // Throws std::invalid_argument naming the first bad setting (keys "ntsm.*").
  NonsingularTerminalSlidingModeController(const NonsingularTerminalSlidingModeSettings& settings,
                                           const NominalModel& model);

  ControllerOutput Update(const ControllerInput& input) override;
  std::string Name() const override { return "ntsm"; }

 private:
  NonsingularTerminalSlidingModeSettings settings_;
  NominalModel model_;
};

}  // namespace frictune
