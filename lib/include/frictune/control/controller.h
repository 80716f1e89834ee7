#pragma once

#include <string>

namespace frictune {

// What a position controller reads at each sample.
struct ControllerInput {
  double angle = 0.0;                   // measured joint angle theta [rad]
  double speed = 0.0;                   // measured or estimated theta' [rad/s]
  double reference_angle = 0.0;         // x_d [rad]
  double reference_speed = 0.0;         // x_d' [rad/s]
  double reference_acceleration = 0.0;  // x_d'' [rad/s^2]

  double Error() const { return angle - reference_angle; }       // e [rad]
  double ErrorRate() const { return speed - reference_speed; }  // e' [rad/s]
};

// What it commands, and what it reports for plots and metrics.
struct ControllerOutput {
  double current = 0.0;               // motor current command I [A], within the limit
  double sliding_variable = 0.0;      // s (0 for controllers without a surface)
  double uncertainty_estimate = 0.0;  // U-hat of eq. (14), or the fixed switching gain
                                      // [rad/s^2] (0 for PID)
};

// A sampled joint position controller. Update() is called once per sample period with
// the measurements held since the last sample; its current is held (zero-order hold)
// until the next call. Controllers keep their own state (integrals, adaptive estimates).
class Controller {
 public:
  virtual ~Controller() = default;
  virtual ControllerOutput Update(const ControllerInput& input) = 0;
  virtual std::string Name() const = 0;
};

}  // namespace frictune
