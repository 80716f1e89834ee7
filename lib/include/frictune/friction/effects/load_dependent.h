#pragma once

#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune::effects {

// load-dependent: Coulomb and static friction that grow with the payload m [kg], whose
// weight loads the gear teeth and bearings (Coulomb's law, friction proportional to the
// normal force):
//   Fc(m) = Fc + kc_load m,   Fs(m) = Fs + ks_load m,
// on both branches, so Fc and Fs are the friction of the unloaded joint.
// Parameters: kc_load, ks_load [N*m/kg].
struct LoadDependent {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static void Modify(const T* p, const FrictionSample& sample, StribeckTerms<T>* terms) {
    terms->coulomb += p[0] * sample.load;
    terms->breakaway += p[1] * sample.load;
  }
};

}  // namespace frictune::effects
