#include "frictune/friction/effects/quadratic_viscous.h"

namespace frictune::effects {

EffectInfo QuadraticViscous::Info() {
  return {EffectKind::kQuadraticViscous, "quadratic-viscous", "cq v |v|, per branch",
          "drag that grows with the square of speed, from churning and turbulent flow of the "
          "lubricant",
          {}, "",
          "Olsson, Astrom, Canudas de Wit, Gafvert and Lischinsky, European Journal of "
          "Control 4(3), 1998 (viscous friction F_v |v|^delta_v sgn(v); here delta_v = 2)"};
}

std::vector<ParameterSpec> QuadraticViscous::Parameters(const Effect&, const DataScale& scale) {
  const double bound = 2.0 * scale.torque / (scale.max_speed * scale.max_speed);
  std::vector<ParameterSpec> specs;
  for (const auto& [name, group] : {std::pair{"cq_pos", ParameterGroup::kPositive},
                                    std::pair{"cq_neg", ParameterGroup::kNegative}}) {
    ParameterSpec spec{name, "N*m*s^2/rad^2", "quadratic drag coefficient", group};
    spec.lower = -bound;
    spec.upper = bound;
    spec.initial = 0.0;
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace frictune::effects
