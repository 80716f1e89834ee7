#include "frictune/control/sliding_mode.h"

#include "frictune/validation.h"

namespace frictune {

SlidingModeController::SlidingModeController(const SlidingModeSettings& settings,
                                             const NominalModel& model)
    : settings_(settings), model_(model) {
  RequireAbove("smc.lambda", settings.lambda, 0.0);
  RequireAtLeast("smc.k", settings.k, 0.0);
  settings.switching.Validate("smc");
}

ControllerOutput SlidingModeController::Update(const ControllerInput& input) {
  const SlidingModeSettings& p = settings_;
  const double s = input.ErrorRate() + p.lambda * input.Error();
  const double acceleration = input.reference_acceleration - p.lambda * input.ErrorRate() -
                              p.k * s - p.switching(s);
  return {model_.Current(input.angle, input.speed, acceleration), s, p.switching.gain};
}

}  // namespace frictune
