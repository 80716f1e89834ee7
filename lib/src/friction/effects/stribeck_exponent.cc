#include "frictune/friction/effects/stribeck_exponent.h"

namespace frictune::effects {

EffectInfo StribeckExponent::Info() {
  return {EffectKind::kStribeckExponent, "stribeck-exponent",
          "exp(-(|v|/vs)^delta) in place of exp(-(v/vs)^2), per branch",
          "the fall from static to Coulomb friction is sharper or slower than the Gaussian "
          "shape the paper assumes (delta = 2)",
          {}, "",
          "Armstrong-Helouvry, Dupont and Canudas de Wit, Automatica 30(7), 1994 (Stribeck "
          "curves with exponents from 0.5 to 2); Bo and Pavelescu, Wear 82(3), 1982"};
}

std::vector<ParameterSpec> StribeckExponent::Parameters(const Effect&, const DataScale&) {
  std::vector<ParameterSpec> specs;
  for (const auto& [name, group] : {std::pair{"delta_pos", ParameterGroup::kPositive},
                                    std::pair{"delta_neg", ParameterGroup::kNegative}}) {
    ParameterSpec spec{name, "-", "Stribeck shape exponent", group, SearchScale::kLinear, false};
    spec.minimum = 0.1;
    spec.lower = 0.3;
    spec.upper = 5.0;
    spec.initial = 2.0;
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace frictune::effects
