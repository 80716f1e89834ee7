#include "frictune/control/nonsingular_terminal_sliding_mode.h"

#include <stdexcept>
#include <string>

#include "frictune/validation.h"

namespace frictune {

NonsingularTerminalSlidingModeController::NonsingularTerminalSlidingModeController(
    const NonsingularTerminalSlidingModeSettings& settings, const NominalModel& model)
    : settings_(settings), model_(model) {
  RequireAbove("ntsm.beta", settings.beta, 0.0);
  const bool odd = settings.p > 0 && settings.q > 0 && settings.p % 2 == 1 && settings.q % 2 == 1;
  const double ratio = settings.q > 0 ? static_cast<double>(settings.p) / settings.q : 0.0;
  if (!odd || !(ratio > 1.0 && ratio < 2.0)) {
    throw std::invalid_argument("ntsm.p and ntsm.q must be positive odd integers with "
                                "1 < p/q < 2, while p = " + std::to_string(settings.p) +
                                " and q = " + std::to_string(settings.q) + " were given");
  }
  settings.switching.Validate("ntsm");
}

ControllerOutput NonsingularTerminalSlidingModeController::Update(const ControllerInput& input) {
  const NonsingularTerminalSlidingModeSettings& p = settings_;
  const double ratio = static_cast<double>(p.p) / p.q;
  const double de = input.ErrorRate();
  const double s = input.Error() + SignedPower(de, ratio) / p.beta;  // eq. (8)
  const double acceleration = input.reference_acceleration -
                              p.beta / ratio * SignedPower(de, 2.0 - ratio) -
                              p.switching(s);
  return {model_.Current(input.angle, input.speed, acceleration), s, p.switching.gain};
}

}  // namespace frictune
