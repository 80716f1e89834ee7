#include "frictune/sim/trajectory.h"

#include <cstdio>

namespace frictune {

std::string FormatTrajectoryCsv(const Trajectory& trajectory) {
  std::string csv =
      "t,x_d,x,e,s,current,u_hat,motor_torque,equilibrator_torque,gravity_torque,"
      "friction_torque,disturbance_torque\n";
  char line[512];
  for (const TrajectorySample& p : trajectory) {
    std::snprintf(line, sizeof line, "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n",
                  p.time, p.reference, p.angle, p.error, p.sliding_variable, p.current,
                  p.uncertainty_estimate, p.motor_torque, p.equilibrator_torque,
                  p.gravity_torque, p.friction_torque, p.disturbance_torque);
    csv += line;
  }
  return csv;
}

}  // namespace frictune
