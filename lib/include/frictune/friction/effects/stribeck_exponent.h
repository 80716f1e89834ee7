#pragma once

#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune::effects {

// stribeck-exponent: the shape exponent delta of exp(-(|v|/vs)^delta), per branch. The
// paper fixes delta = 2 (Gaussian decay, eq. (25)); measured curves often fall off more
// sharply or more slowly. Parameters: delta_pos, delta_neg [-].
struct StribeckExponent {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static void Modify(const T* p, StribeckTerms<T>* terms) {
    terms->shaped = true;
    terms->exponent = p[terms->branch];
  }
};

}  // namespace frictune::effects
