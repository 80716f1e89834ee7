#pragma once

namespace frictune {

// The drive that turns motor current into joint torque, paper eq. (2) and (26):
// torque = i1 * eta1 * kT * current. Defaults are the paper's (section 4).
struct Drive {
  double gear_ratio = 630.0;       // i1, total transmission ratio [-], > 0
  double efficiency = 0.9;         // eta1, reducer efficiency [-], in (0, 1]
  double torque_constant = 0.035;  // kT, motor torque constant [N*m/A], > 0

  // Joint torque per ampere of motor current [N*m/A].
  double TorquePerAmpere() const { return gear_ratio * efficiency * torque_constant; }

  // Throws std::invalid_argument naming the first value out of range by its
  // configuration key, e.g. "drive.efficiency (eta1) must be in [0, 1], while 1.5 was given".
  void Validate() const;
};

}  // namespace frictune
