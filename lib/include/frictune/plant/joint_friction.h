#pragma once

#include "frictune/friction/friction_model.h"
#include "frictune/friction/model_json.h"

namespace frictune {

// The friction of one joint: a friction model (the base Stribeck model of eq. (25) and
// its effects) with its parameters, or none.
//
// Eq. (25) jumps from -Fs_neg to +Fs_pos at v = 0; a fixed-step integrator would then
// switch the friction sign every substep while the joint sticks and chatter numerically.
// So a static model is made continuous through zero: inside the band |v| < band the
// torque is the straight line from 0 to the model's value at +-band (a steep viscous
// "stiction" slope Fs/band that holds the joint nearly still: it creeps at
// v = T / (Fs/band) under a torque T below breakaway) and exact outside the band. A LuGre
// model needs no band: its bristle state passes through zero smoothly. It is advanced
// once per integration step (Advance), and held within the step.
//
// Inputs beside the joint's angle and speed: the gearbox temperature and the payload,
// which the temperature and load-dependent effects read. The inertia effect's J is the
// plant's inertia (Manipulator adds it), not friction.
struct JointFriction {
  bool enabled = true;
  ParameterizedModel model = PaperTable2Model();
  double zero_speed_band = 0.005;  // half-width of the linear region [rad/s], > 0
  double temperature = 25.0;       // gearbox temperature [degC]
  double load = 0.0;               // payload [kg]; the plant sets its own

  // Friction torque [N*m] opposing the joint speed `speed` [rad/s] at `angle` [rad], with
  // LuGre's state as it stands (null, or not yet started: its steady state).
  double Torque(double angle, double speed, const FrictionState<double>* state = nullptr) const;
  // Moves LuGre's state to `time` [s] at the joint's angle and speed; nothing for a
  // static model.
  void Advance(double time, double angle, double speed, FrictionState<double>* state) const;
  // J of the inertia effect [kg*m^2]; 0 without it.
  double Inertia() const;
  // Steepest slope dT/dv [N*m*s/rad]: inside the band, max |T(+-band)| / band over the
  // joint's positions. The integrator's step must resolve J / slope.
  double StictionSlope() const;
  // Throws std::invalid_argument naming a negative or non-finite value, or a parameter
  // count that does not match the model.
  void Validate() const;

 private:
  FrictionSample Sample(double angle, double speed) const;
};

}  // namespace frictune
