#pragma once

#include "frictune/plant/manipulator.h"

namespace frictune {

// What a controller knows about the plant: eq. (5) with the nominal payload (not the
// true one), the equilibrator, and the friction model used for compensation (disabled
// when compensation is off). It turns a desired joint acceleration into the current of
// eq. (7), (13) or (15): I = J/(kT i1 eta1) (a - (T_G - T_R - T_f)/J), clamped to the
// drive's current limit, which the controller designer knows.
class NominalModel {
 public:
  // Throws std::invalid_argument for a current limit that is not > 0.
  NominalModel(const Manipulator& model, double current_limit);

  // Current [A] for the desired acceleration [rad/s^2] at the measured angle and speed.
  double Current(double angle, double speed, double acceleration) const;
  double current_limit() const { return current_limit_; }
  const Manipulator& model() const { return model_; }

 private:
  Manipulator model_;
  double current_limit_;
};

}  // namespace frictune
