#pragma once

#include <string>
#include <vector>

namespace frictune {

// The desired joint trajectory x_d(t) and its first two derivatives.
struct ReferenceSample {
  double angle = 0.0;         // x_d [rad]
  double speed = 0.0;         // x_d' [rad/s]
  double acceleration = 0.0;  // x_d'' [rad/s^2]
};

// kind:
//   sinusoid        x_d = offset + amplitude sin(angular_frequency t) (the paper's scenario:
//                   amplitude 0.1 rad, 1 rad/s)
//   step            x_d = offset, then offset + amplitude from start_time on
//   point-to-point  quintic from offset to offset + amplitude over
//                   [start_time, start_time + move_time], zero speed and acceleration at
//                   both ends
struct ReferenceSettings {
  std::string kind = "sinusoid";
  double amplitude = 0.1;          // [rad], finite
  double angular_frequency = 1.0;  // [rad/s], >= 0
  double offset = 0.0;             // [rad], finite
  double start_time = 0.0;         // [s], >= 0
  double move_time = 2.0;          // [s], > 0

  ReferenceSample At(double time) const;
  // Throws std::invalid_argument naming the first bad value (keys "reference.*").
  void Validate() const;
  static const std::vector<std::string>& Kinds();
};

}  // namespace frictune
