#pragma once

#include "frictune/data/drive.h"
#include "frictune/plant/equilibrator.h"
#include "frictune/plant/joint_friction.h"

namespace frictune {

// The geometry and masses of the one-joint picking manipulator. theta is the arm's angle
// below horizontal [rad]; gravity therefore accelerates increasing theta.
struct ManipulatorParameters {
  double rotor_inertia = 6.5e-6;  // motor rotor + first gear stage, at the motor [kg*m^2], >= 0
  double arm_mass = 1.2;          // arm tube and gripper [kg], >= 0
  double arm_length = 0.6;        // pivot to the payload [m], > 0
  double arm_center_of_mass = 0.3;  // pivot to the arm's centre of mass [m], >= 0
  double arm_inertia = 0.144;     // arm about the pivot [kg*m^2], >= 0
  double payload = 0.5;           // point mass at arm_length [kg], >= 0
  double gravity = 9.81;          // [m/s^2], >= 0
};

// The plant of eqs. (1)-(2):
//   J theta'' = i1 eta1 kT I - T_R(theta) + T_G(theta) - T_f(theta') + D(t),
// with J = i1^2 J_rotor + J_arm + m_payload L^2 (+ the friction model's inertia effect)
// and T_G = g (m_arm l_c + m_payload L) cos(theta). The friction reads the payload as its
// load.
//
// Inputs: motor current I [A], disturbance D [N*m]. State: theta [rad], theta' [rad/s].
// Output: theta'' [rad/s^2].
class Manipulator {
 public:
  // Throws std::invalid_argument naming the first value out of range.
  Manipulator(const ManipulatorParameters& parameters, const Drive& drive,
              const EquilibratorParameters& equilibrator, const JointFriction& friction);

  // Equivalent inertia at the joint J [kg*m^2], eq. (1).
  double Inertia() const { return inertia_; }
  // Joint torque per ampere i1 eta1 kT [N*m/A], eq. (2).
  double TorquePerAmpere() const { return drive_.TorquePerAmpere(); }
  double GravityTorque(double angle) const;                                   // T_G [N*m]
  double EquilibratorTorque(double angle) const { return equilibrator_.Torque(angle); }  // T_R
  // T_f [N*m], with LuGre's state where the model has one (null: its steady state).
  double FrictionTorque(double angle, double speed,
                        const FrictionState<double>* state = nullptr) const {
    return friction_.Torque(angle, speed, state);
  }
  // T_G - T_R - T_f: the torque on the joint other than the motor's and D [N*m].
  double PassiveTorque(double angle, double speed,
                       const FrictionState<double>* state = nullptr) const;

  // theta'' [rad/s^2] from eq. (1)-(2).
  double Acceleration(double angle, double speed, double current, double disturbance,
                      const FrictionState<double>* state = nullptr) const;
  // The current that gives `acceleration` with D = 0: eq. (2) solved for I [A].
  double CurrentFor(double angle, double speed, double acceleration) const;

  // Kinetic plus gravity and gas-spring potential energy [J]; conserved when the current,
  // friction and disturbance are zero.
  double Energy(double angle, double speed) const;

  const ManipulatorParameters& parameters() const { return parameters_; }
  const JointFriction& friction() const { return friction_; }

 private:
  ManipulatorParameters parameters_;
  Drive drive_;
  Equilibrator equilibrator_;
  JointFriction friction_;
  double inertia_;
  double gravity_moment_;  // g (m_arm l_c + m_payload L) [N*m]
};

}  // namespace frictune
