#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace frictune {

// One control sample of a closed-loop run: the state at the sample instant and the
// current held over the following period.
struct TrajectorySample {
  double time = 0.0;                  // t [s]
  double reference = 0.0;             // x_d [rad]
  double angle = 0.0;                 // x = theta, true [rad]
  double error = 0.0;                 // e = x - x_d [rad]
  double sliding_variable = 0.0;      // s
  double current = 0.0;               // applied (saturated) current [A]
  double uncertainty_estimate = 0.0;  // U-hat [rad/s^2]
  double motor_torque = 0.0;          // i1 eta1 kT I [N*m]
  double equilibrator_torque = 0.0;   // T_R [N*m]
  double gravity_torque = 0.0;        // T_G [N*m]
  double friction_torque = 0.0;       // T_f [N*m]
  double disturbance_torque = 0.0;    // D [N*m]
};

using Trajectory = std::vector<TrajectorySample>;

// CSV with a header line: t,x_d,x,e,s,current,u_hat,motor_torque,equilibrator_torque,
// gravity_torque,friction_torque,disturbance_torque (SI units, as above).
std::string FormatTrajectoryCsv(const Trajectory& trajectory);

// The same columns as JSON, one array per column under its CSV name:
// {"t": [...], "x_d": [...], ..., "disturbance_torque": [...]}.
nlohmann::json TrajectoryToJson(const Trajectory& trajectory);

}  // namespace frictune
