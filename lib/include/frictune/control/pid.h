#pragma once

#include <string>

#include "frictune/control/controller.h"
#include "frictune/control/nominal_model.h"

namespace frictune {

// PID on the position error, with the nominal model's feed-forward (x_d'', gravity,
// equilibrator and, with compensation, friction) like the sliding-mode laws.
struct PidSettings {
  double kp = 400.0;  // proportional gain [1/s^2], >= 0
  double ki = 800.0;  // integral gain [1/s^3], >= 0
  double kd = 40.0;   // derivative gain on e' [1/s], >= 0
};

//   I = J/(kT i1 eta1) [ x_d'' - kp e - ki int(e) - kd e' - (T_G - T_R - T_f)/J ]
// The integral stops while the current is at its limit (conditional integration), so it
// does not wind up during saturation.
// Input: ControllerInput. Output: current [A]. State: int(e) [rad*s].
class PidController final : public Controller {
 public:
  // Throws std::invalid_argument naming the first bad setting (keys "pid.*").
  PidController(const PidSettings& settings, const NominalModel& model, double sample_time_s);

  ControllerOutput Update(const ControllerInput& input) override;
  std::string Name() const override { return "pid"; }

 private:
  PidSettings settings_;
  NominalModel model_;
  double sample_time_s_;
  double error_integral_ = 0.0;
};

}  // namespace frictune
