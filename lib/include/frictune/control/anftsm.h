#pragma once

#include <string>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"
#include "frictune/control/switching_function.h"

namespace frictune {

// Settings of the adaptive nonsingular fast terminal sliding-mode controller. The paper
// gives a1, a2, k1, k2, eta and Delta (section 4); k and gamma are frictune's choice
// (docs/simulation.md says why).
struct AnftsmSettings {
  double a1 = 2.0;     // exponent on e in eq. (10) [-], > a2
  double a2 = 1.5;     // exponent on e' in eq. (10) [-], in (1, 2)
  double k1 = 200.0;   // weight of |e|^a1 in eq. (10) [rad^(1-a1)], > 0
  double k2 = 10.0;    // weight of |e'|^a2 in eq. (10) [s^a2 rad^(1-a2)], > 0
  double k = 5.0;      // exponential approach coefficient of eq. (12) [1/s^2], >= 0
  double eta = 0.1;    // switching margin of eq. (12) [rad/s^2], > 0
  double gamma = 1e4;  // adaptive gain of eq. (14) [1/s^4], > 0
  double initial_estimate = 0.0;   // U-hat(0) [rad/s^2], in [0, estimate_limit]
  double estimate_limit = 100.0;   // projection bound on U-hat [rad/s^2], > 0
  double adaptation_dead_zone = 5e-4;  // no adaptation while |s| <= this [rad], >= 0
  SwitchingFunction switching;     // sat with Delta = 0.05 (section 4), or sgn
};

// ANFTSM, eqs. (10), (14), (15):
//   s = e + k1 |e|^a1 sgn(e) + k2 |e'|^a2 sgn(e')                                (10)
//   U-hat' = gamma k2 a2 |e'|^(a2-1) |s|                                          (14)
//   I = J/(kT i1 eta1) [ -(1/(k2 a2)) |e'|^(2-a2) sgn(e') (1 + k1 a1 |e|^(a1-1))
//        - k s - (U-hat + eta) sat(s) - (T_G - T_R - T_f)/J + x_d'' ]             (15)
// Every power has a positive exponent, so I is finite for e = 0, e' != 0 and e' = 0.
// U-hat is integrated with the sample period (explicit Euler), frozen while |s| is
// inside the adaptation dead zone, and projected onto [0, estimate_limit]: with sat the
// state settles inside the boundary layer with |s| > 0 under a persistent disturbance,
// and eq. (14) alone would integrate that residual for ever.
//
// Input: ControllerInput. Output: current [A], s [rad], U-hat [rad/s^2].
// State: U-hat [rad/s^2].
class AnftsmController final : public Controller {
 public:
  // Throws std::invalid_argument naming the first bad setting (keys "anftsm.*").
  AnftsmController(const AnftsmSettings& settings, const NominalModel& model,
                   double sample_time_s);

  ControllerOutput Update(const ControllerInput& input) override;
  std::string Name() const override { return "anftsm"; }

  // s of eq. (10).
  double SlidingVariable(double error, double error_rate) const;

 private:
  AnftsmSettings settings_;
  NominalModel model_;
  double sample_time_s_;
  double estimate_;
};

}  // namespace frictune
