#include "frictune/control/pid.h"

#include <cmath>

#include "frictune/validation.h"

namespace frictune {

PidController::PidController(const PidSettings& settings, const NominalModel& model,
                             double sample_time_s)
    : settings_(settings), model_(model), sample_time_s_(sample_time_s) {
  RequireAtLeast("pid.kp", settings.kp, 0.0);
  RequireAtLeast("pid.ki", settings.ki, 0.0);
  RequireAtLeast("pid.kd", settings.kd, 0.0);
  RequireAbove("control.sample_time", sample_time_s, 0.0);
}

ControllerOutput PidController::Update(const ControllerInput& input) {
  const PidSettings& p = settings_;
  const double e = input.Error();
  const double acceleration = input.reference_acceleration - p.kp * e -
                              p.ki * error_integral_ - p.kd * input.ErrorRate();
  ControllerOutput output;
  output.current = model_.Current(input.angle, input.speed, acceleration);
  if (std::abs(output.current) < model_.current_limit()) error_integral_ += sample_time_s_ * e;
  return output;
}

}  // namespace frictune
