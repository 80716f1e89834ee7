#include "frictune/control/terminal_sliding_mode.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "frictune/validation.h"

namespace frictune {
namespace {

void RequireOddPositive(const std::string& key, int value) {
  if (value <= 0 || value % 2 == 0) {
    throw std::invalid_argument(key + " must be a positive odd integer, while " +
                                std::to_string(value) + " was given");
  }
}

}  // namespace

TerminalSlidingModeController::TerminalSlidingModeController(
    const TerminalSlidingModeSettings& settings, const NominalModel& model)
    : settings_(settings), model_(model) {
  RequireAbove("tsm.alpha", settings.alpha, 0.0);
  RequireOddPositive("tsm.q", settings.q);
  RequireOddPositive("tsm.p", settings.p);
  if (settings.q >= settings.p) {
    throw std::invalid_argument("tsm.q must be < tsm.p, while q = " + std::to_string(settings.q) +
                                " and p = " + std::to_string(settings.p) + " were given");
  }
  RequireAbove("tsm.error_floor", settings.error_floor, 0.0);
  settings.switching.Validate("tsm");
}

ControllerOutput TerminalSlidingModeController::Update(const ControllerInput& input) {
  const TerminalSlidingModeSettings& p = settings_;
  const double ratio = static_cast<double>(p.q) / p.p;
  const double e = input.Error();
  const double s = input.ErrorRate() + p.alpha * SignedPower(e, ratio);  // eq. (6)
  const double floored = std::max(std::abs(e), p.error_floor);
  const double acceleration = input.reference_acceleration -
                              p.alpha * ratio * std::pow(floored, ratio - 1.0) * input.ErrorRate() -
                              p.switching(s);  // eq. (7)
  return {model_.Current(input.angle, input.speed, acceleration), s, p.switching.gain};
}

}  // namespace frictune
