#pragma once

#include <string>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"
#include "frictune/control/switching_function.h"

namespace frictune {

// Conventional sliding mode with a linear surface, the baseline of Figures 10-11.
struct SlidingModeSettings {
  double lambda = 5.0;           // slope of the surface s = e' + lambda e [1/s], > 0
  double k = 5.0;                // exponential approach coefficient [1/s], >= 0
  FixedSwitching switching;      // (U + eta) sat(s) with U = 5 rad/s^2, eta = 0.1, Delta = 0.05
};

//   s = e' + lambda e
//   I = J/(kT i1 eta1) [ x_d'' - lambda e' - k s - (U + eta) sat(s) - (T_G - T_R - T_f)/J ]
// Input: ControllerInput. Output: current [A], s [rad/s], U [rad/s^2]. State: none.
class SlidingModeController final : public Controller {
 public:
  // Throws std::invalid_argument naming the first bad setting (keys "smc.*").
  SlidingModeController(const SlidingModeSettings& settings, const NominalModel& model);

  ControllerOutput Update(const ControllerInput& input) override;
  std::string Name() const override { return "smc"; }

 private:
  SlidingModeSettings settings_;
  NominalModel model_;
};

}  // namespace frictune
