#pragma once

#include <cmath>

#include "frictune/friction/stribeck.h"

namespace frictune {

// Stribeck friction, eq. (25), made continuous through zero speed. Eq. (25) jumps from
// -Fs_neg to +Fs_pos at v = 0; a fixed-step integrator would then switch the friction
// sign every substep while the joint sticks and chatter numerically. Inside the band
// |v| < band the torque is the straight line from 0 to the model's value at +-band: a
// steep viscous "stiction" slope Fs/band that holds the joint nearly still (it creeps at
// v = T / (Fs/band) under a torque T below breakaway) and is exact outside the band.
// `x` holds the eight parameters of eq. (27); T may be double or a Ceres Jet.
template <typename T>
T RegularizedStribeckTorque(const T* x, double speed, double band) {
  if (std::abs(speed) >= band) return StribeckTorque(x, speed);
  return StribeckTorque(x, std::copysign(band, speed)) * (std::abs(speed) / band);
}

// The friction of one joint: a Stribeck model with its zero-speed band, or none.
struct JointFriction {
  bool enabled = true;
  StribeckParameters parameters = StribeckParameters::PaperTable2();
  double zero_speed_band = 0.005;  // half-width of the linear region [rad/s], > 0

  // Friction torque [N*m] opposing the joint speed `speed` [rad/s].
  double Torque(double speed) const {
    return enabled ? RegularizedStribeckTorque(parameters.data(), speed, zero_speed_band) : 0.0;
  }
  // Steepest slope dT/dv [N*m*s/rad]: inside the band, max(Fs)/band. The integrator's
  // step must resolve J / slope.
  double StictionSlope() const;
  // Throws std::invalid_argument naming a negative or non-finite value.
  void Validate() const;
};

}  // namespace frictune
