#include "frictune/friction/effects/inertia.h"

#include <algorithm>

namespace frictune::effects {

EffectInfo Inertia::Info() {
  return {EffectKind::kInertia, "inertia", "J a",
          "in a log that is not at steady speed part of the measured torque accelerates the "
          "joint's own inertia",
          {"acceleration|time"}, "",
          "Swevers, Verdonck and De Schutter, IEEE Control Systems 27(5), 2007 (dynamic "
          "identification of robot joints with exciting trajectories)"};
}

std::vector<ParameterSpec> Inertia::Parameters(const Effect&, const DataScale& scale) {
  ParameterSpec inertia{"inertia", "kg*m^2", "inertia seen at the joint"};
  const double acceleration = std::max(scale.max_acceleration, 1e-6);
  inertia.lower = -2.0 * scale.torque / acceleration;
  inertia.upper = 2.0 * scale.torque / acceleration;
  inertia.initial = 0.0;
  inertia.needs_variation_of = "acceleration";
  return {inertia};
}

}  // namespace frictune::effects
