#pragma once

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"

namespace frictune::testing {

// A nominal model without friction, so the current is J (a - (T_G - T_R)) / (i1 eta1 kT)
// exactly; the current limit is far away unless given.
inline NominalModel FrictionlessModel(double current_limit = 1e9) {
  JointFriction none;
  none.enabled = false;
  return NominalModel(Manipulator(ManipulatorParameters{}, Drive{}, EquilibratorParameters{}, none),
                      current_limit);
}

// A zero reference, so the measured angle and speed are e and e'.
inline ControllerInput ErrorInput(double error, double error_rate) {
  ControllerInput input;
  input.angle = error;
  input.speed = error_rate;
  return input;
}

}  // namespace frictune::testing
