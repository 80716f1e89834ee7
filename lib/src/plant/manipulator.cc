#include "frictune/plant/manipulator.h"

#include <cmath>

#include "frictune/validation.h"

namespace frictune {
namespace {

const ManipulatorParameters& Validated(const ManipulatorParameters& p) {
  RequireAtLeast("plant.rotor_inertia", p.rotor_inertia, 0.0);
  RequireAtLeast("plant.arm_mass", p.arm_mass, 0.0);
  RequireAbove("plant.arm_length", p.arm_length, 0.0);
  RequireAtLeast("plant.arm_center_of_mass", p.arm_center_of_mass, 0.0);
  RequireAtLeast("plant.arm_inertia", p.arm_inertia, 0.0);
  RequireAtLeast("plant.payload", p.payload, 0.0);
  RequireAtLeast("plant.gravity", p.gravity, 0.0);
  return p;
}

const Drive& Validated(const Drive& drive) {
  drive.Validate();
  return drive;
}

JointFriction Validated(JointFriction friction, double payload) {
  friction.load = payload;
  friction.Validate();
  return friction;
}

}  // namespace

Manipulator::Manipulator(const ManipulatorParameters& parameters, const Drive& drive,
                         const EquilibratorParameters& equilibrator,
                         const JointFriction& friction)
    : parameters_(Validated(parameters)),
      drive_(Validated(drive)),
      equilibrator_(equilibrator),
      friction_(Validated(friction, parameters.payload)) {
  const auto& p = parameters_;
  inertia_ = drive_.gear_ratio * drive_.gear_ratio * p.rotor_inertia + p.arm_inertia +
             p.payload * p.arm_length * p.arm_length + friction_.Inertia();
  RequireAbove("plant inertia J (rotor, arm and payload together)", inertia_, 0.0);
  gravity_moment_ = p.gravity * (p.arm_mass * p.arm_center_of_mass + p.payload * p.arm_length);
}

double Manipulator::GravityTorque(double angle) const {
  return gravity_moment_ * std::cos(angle);
}

double Manipulator::PassiveTorque(double angle, double speed,
                                  const FrictionState<double>* state) const {
  return GravityTorque(angle) - EquilibratorTorque(angle) - FrictionTorque(angle, speed, state);
}

double Manipulator::Acceleration(double angle, double speed, double current, double disturbance,
                                 const FrictionState<double>* state) const {
  return (TorquePerAmpere() * current + PassiveTorque(angle, speed, state) + disturbance) /
         inertia_;
}

double Manipulator::CurrentFor(double angle, double speed, double acceleration) const {
  return (inertia_ * acceleration - PassiveTorque(angle, speed)) / TorquePerAmpere();
}

double Manipulator::Energy(double angle, double speed) const {
  return 0.5 * inertia_ * speed * speed - gravity_moment_ * std::sin(angle) +
         equilibrator_.PotentialEnergy(angle);
}

}  // namespace frictune
