#pragma once

#include <array>
#include <functional>
#include <stdexcept>
#include <string>

#include "frictune/control/controller.h"
#include "frictune/plant/disturbance.h"
#include "frictune/plant/manipulator.h"
#include "frictune/sim/encoder.h"
#include "frictune/sim/reference.h"
#include "frictune/sim/trajectory.h"

namespace frictune {

// Digital control as on a real drive.
struct DigitalControlSettings {
  double sample_time = 1e-3;   // controller period [s], > 0
  int substeps = 4;            // RK4 steps of the plant per period [-], >= 1
  double current_limit = 3.0;  // drive saturation |I| <= this [A], > 0
};

// A closed-loop run stopped because the state or the controller left the finite numbers
// (or the joint turned further than kDivergedAngle): what() is "diverged at t = T s: ...".
class SimulationDiverged : public std::runtime_error {
 public:
  SimulationDiverged(double time, const std::string& what);
  double time() const { return time_; }  // the first sample that diverged [s]

 private:
  double time_;
};

// The closed loop: at each sample t_k = k Ts the controller reads the sensor and the
// reference and sets the current, which the drive saturates and holds (zero-order hold)
// while the plant is integrated to t_k+1 by `substeps` fixed RK4 steps; the disturbance
// is evaluated at every RK4 stage.
class Simulator {
 public:
  // Throws std::invalid_argument naming a bad sample time, substep count or limit, or a
  // substep too long for the friction's stiction slope (RK4 needs h * slope / J <= 2).
  Simulator(const Manipulator& plant, const Disturbance& disturbance,
            const ReferenceSettings& reference, const DigitalControlSettings& settings);

  using State = std::array<double, 2>;  // theta [rad], theta' [rad/s]

  // |theta| beyond which a run counts as diverged [rad]: 160,000 turns, far past any
  // joint's travel, while e^2 integrated over a run stays far from overflow.
  static constexpr double kDivergedAngle = 1e6;

  // Receives each sample as it is made; returning false ends the run there.
  using SampleSink = std::function<bool(const TrajectorySample&)>;
  // Runs from `initial` for `duration` [s] (rounded to whole periods), handing `sink` one
  // sample per period, Periods() + 1 in all, the last at the end. Throws
  // SimulationDiverged at the first sample with a value that is not finite or an angle
  // beyond kDivergedAngle, so no NaN or Inf leaves.
  void Stream(Controller& controller, Encoder& encoder, const State& initial,
              double duration, const SampleSink& sink) const;

  // Whole periods of `sample_time` in `duration` [s], at least one; throws for a duration
  // not > 0.
  static long Periods(double duration, double sample_time);

  // Plant derivative with the current held: (theta', theta''), with LuGre's state where
  // the friction has one.
  State Derivative(double time, const State& state, double current,
                   const FrictionState<double>* friction = nullptr) const;

 private:
  Manipulator plant_;
  Disturbance disturbance_;
  ReferenceSettings reference_;
  DigitalControlSettings settings_;
};

}  // namespace frictune
