#include "frictune/friction/effects/position_ripple.h"

#include <algorithm>
#include <string>

namespace frictune::effects {

EffectInfo PositionRipple::Info() {
  return {EffectKind::kPositionRipple, "position-ripple",
          "sum_k a_k sin(2 pi k x / P) + b_k cos(2 pi k x / P), k = 1..K",
          "torque that repeats with the joint angle, from cogging, gear-mesh stiffness or an "
          "eccentric bearing",
          {"position"}, "harmonics=K (1 to 8, default 2); the period P is found from the data",
          "Jahns and Soong, IEEE Transactions on Industrial Electronics 43(2), 1996 (cogging "
          "and torque ripple of permanent-magnet drives); Bittencourt et al., IEEE/RSJ IROS "
          "2010 (friction against joint angle)"};
}

std::vector<ParameterSpec> PositionRipple::Parameters(const Effect& effect,
                                                      const DataScale& scale) {
  ParameterSpec period{"ripple_period", "rad", "period of the ripple in position",
                       ParameterGroup::kShared, SearchScale::kLinear, false};
  period.minimum = 0.0;
  period.minimum_excluded = true;
  period.needs_variation_of = "position";
  if (scale.position_period > 0.0) {
    // A few periodogram bins either side of the peak: the bin width in period is P^2/span.
    const double span = std::max(scale.position_span, scale.position_period);
    const double width = std::min(0.2, 3.0 * scale.position_period / span);
    period.lower = scale.position_period * (1.0 - width);
    period.upper = scale.position_period * (1.0 + width);
  } else {
    period.lower = 1e-3;
    period.upper = std::max(scale.position_span, 2e-3);
  }
  std::vector<ParameterSpec> specs = {period};
  for (int k = 1; k <= effect.harmonics; ++k) {
    for (const char* part : {"a", "b"}) {
      ParameterSpec spec{"ripple_" + std::string(part) + std::to_string(k), "N*m",
                         std::string(part[0] == 'a' ? "sine" : "cosine") + " amplitude of harmonic " +
                             std::to_string(k)};
      spec.lower = -scale.torque;
      spec.upper = scale.torque;
      spec.initial = 0.0;
      spec.needs_variation_of = "position";
      specs.push_back(spec);
    }
  }
  return specs;
}

}  // namespace frictune::effects
