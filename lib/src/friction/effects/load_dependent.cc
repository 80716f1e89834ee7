#include "frictune/friction/effects/load_dependent.h"

#include <algorithm>

namespace frictune::effects {

EffectInfo LoadDependent::Info() {
  return {EffectKind::kLoadDependent, "load-dependent",
          "Fc + kc_load m and Fs + ks_load m, both branches",
          "the payload's weight presses on the gear teeth and bearings, and Coulomb and static "
          "friction grow with that normal force",
          {"load"}, "",
          "Bittencourt, Wernholt, Sander-Tavallaey and Brogardh, IEEE/RSJ IROS 2010 (load and "
          "temperature effects in robot joints); Hamon, Gautier and Garrec, IEEE ICRA 2011 "
          "(dry friction with load dependence in multi-DOF robots)"};
}

std::vector<ParameterSpec> LoadDependent::Parameters(const Effect&, const DataScale& scale) {
  const double load = std::max(scale.max_load, 1e-3);
  std::vector<ParameterSpec> specs;
  for (const auto& [name, meaning] :
       {std::pair{"kc_load", "Coulomb torque per kilogram of payload"},
        std::pair{"ks_load", "static torque per kilogram of payload"}}) {
    ParameterSpec spec{name, "N*m/kg", meaning};
    spec.lower = -2.0 * scale.torque / load;
    spec.upper = 2.0 * scale.torque / load;
    spec.initial = 0.0;
    spec.needs_variation_of = "load";
    specs.push_back(spec);
  }
  return specs;
}

}  // namespace frictune::effects
