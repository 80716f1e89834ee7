#include "frictune/friction/effects/inertia.h"

#include <algorithm>
#include <cmath>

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
  inertia.needs_variation_of = "acceleration";
  // No inertia can need more than twice the largest torque at the largest acceleration:
  // the box when the log gives no estimate of J.
  const double physical = 2.0 * scale.torque / std::max(scale.max_acceleration, 1e-6);
  if (!std::isfinite(scale.inertia_standard_error)) {
    inertia.lower = -physical;
    inertia.upper = physical;
    inertia.initial = 0.0;
    return {inertia};
  }
  // Around the least-squares estimate J_hat of the log (DataScale). That fit leaves the
  // Stribeck excess and any other effect out, so its error is not only statistical; the
  // half-width allows for each source with a wide margin:
  //   - 2 |J_hat|: a bias as large as twice the estimate (a true J from -J_hat to
  //     3 J_hat), and a true J of 0 lies at least |J_hat| inside the box;
  //   - 20 standard errors: the residual of that fit is the Stribeck excess more than
  //     white noise, so its standard error is only indicative;
  //   - a floor of 1/50 of the physical half-width (J a of 4 % of the largest torque at
  //     the largest acceleration), for noise-free data with J_hat near 0.
  // A box that wide still spends a global search's effort on J no more than needed: the
  // physical box, 10 to 15 times wider on a sinusoid, lets an error in J dominate the cost
  // while the GA's population loses its diversity in the Stribeck genes
  // (docs/effects.md).
  const double half_width = std::max({2.0 * std::abs(scale.inertia_estimate),
                                      20.0 * scale.inertia_standard_error, physical / 50.0});
  inertia.lower = scale.inertia_estimate - half_width;
  inertia.upper = scale.inertia_estimate + half_width;
  inertia.initial = scale.inertia_estimate;
  return {inertia};
}

}  // namespace frictune::effects
