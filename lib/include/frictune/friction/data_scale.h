#pragma once

#include <limits>
#include <string>

namespace frictune {

// The sizes of a data set that default parameter bounds are scaled to, so that a
// motor-side sweep of a few mN*m and a joint at tens of N*m both work without flags.
// A signal that is absent has span 0.
struct DataScale {
  double torque = 1.0;       // max |torque| [N*m], > 0
  double min_speed = 0.01;   // min |speed| [rad/s], > 0
  double max_speed = 1.0;    // max |speed| [rad/s], > 0
  double temperature_mean = 0.0, temperature_span = 0.0;  // [degC]
  double max_load = 0.0;           // max |load| [kg]
  double max_acceleration = 0.0;   // max |acceleration| [rad/s^2]
  // The inertia estimated from the log by linear least squares, and its standard error
  // [kg*m^2] (identify/inertia_estimate.h); an infinite error when the acceleration is
  // absent or cannot be told from the friction, which leaves the inertia its wide box.
  double inertia_estimate = 0.0;
  double inertia_standard_error = std::numeric_limits<double>::infinity();
  double position_span = 0.0;      // max - min position [rad]
  // Dominant period of the torque in position [rad] once the speed dependence is
  // removed (identify/position_period.h finds it); 0 when unknown.
  double position_period = 0.0;
};

}  // namespace frictune
