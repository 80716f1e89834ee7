#pragma once

namespace frictune {

// The signals a friction model reads at one instant, in SI units. The base model of
// eq. (25) reads the speed only; each effect reads the signals it names
// (EffectInfo::columns), and a signal that no effect of the model reads may hold anything.
struct FrictionSample {
  double speed = 0.0;         // joint speed [rad/s], never zero for a measurement
  double position = 0.0;      // joint angle [rad]
  double temperature = 0.0;   // gearbox or lubricant temperature [degC]
  double load = 0.0;          // payload [kg]
  double acceleration = 0.0;  // joint acceleration [rad/s^2]
  double time = 0.0;          // [s], increasing along a log
};

}  // namespace frictune
