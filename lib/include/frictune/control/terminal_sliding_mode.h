#pragma once

#include <string>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"
#include "frictune/control/switching_function.h"

namespace frictune {

// Terminal sliding mode, eqs. (6)-(7).
struct TerminalSlidingModeSettings {
  double alpha = 5.0;            // weight of the terminal term [rad^(1-q/p)/s], > 0
  int q = 5;                     // odd, 0 < q < p
  int p = 7;                     // odd
  double error_floor = 1e-4;     // |e| used in the singular term is at least this [rad], > 0
  FixedSwitching switching;      // (U + eta) sat(s) with U = 5 rad/s^2, eta = 0.1, Delta = 0.05
};

//   s = e' + alpha |e|^(q/p) sgn(e)                                               (6)
//   I = J/(kT i1 eta1) [ x_d'' - (T_G - T_R - T_f)/J
//        - alpha (q/p) |e|^(q/p-1) e' - (U + eta) sgn(s) ]                          (7)
// q/p - 1 < 0 makes eq. (7) singular at e = 0, e' != 0 (the paper's point against TSM);
// |e| is floored at error_floor there so the command stays finite, and the current
// limit does the rest, as on a real drive.
// Input: ControllerInput. Output: current [A], s [rad/s], U [rad/s^2]. State: none.
class TerminalSlidingModeController final : public Controller {
 public:
  // Throws std::invalid_argument naming the first bad setting (keys "tsm.*").
  TerminalSlidingModeController(const TerminalSlidingModeSettings& settings,
                                const NominalModel& model);

  ControllerOutput Update(const ControllerInput& input) override;
  std::string Name() const override { return "tsm"; }

 private:
  TerminalSlidingModeSettings settings_;
  NominalModel model_;
};

}  // namespace frictune
