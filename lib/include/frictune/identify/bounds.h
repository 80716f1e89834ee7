#pragma once

#include <string>

#include "frictune/data/measurements.h"
#include "frictune/friction/stribeck.h"

namespace frictune {

// The search box of the eight Stribeck parameters.
struct StribeckBounds {
  StribeckParameters lower;
  StribeckParameters upper;

  // Throws std::invalid_argument naming the parameter whose bounds are not finite with
  // lower < upper, or that allow a Stribeck speed <= 0 or a negative Fc or Fs.
  void Validate() const;
  bool Contains(const StribeckParameters& p) const;
  // Sets one parameter's bounds from "NAME=LOWER:UPPER" (the --bound option).
  void Apply(const std::string& assignment);
};

// Bounds scaled to the data, so a motor-side sweep of a few mN*m and a joint at tens of
// N*m both work without flags. With tau = max |torque|, v_max = max |speed| and
// v_min = min |speed|:
//   Fc, Fs in [0, 2 tau]        vs in [v_min / 10, 2 v_max]     sigma in [0, 2 tau / v_max]
StribeckBounds DefaultStribeckBounds(const Measurements& data);

}  // namespace frictune
