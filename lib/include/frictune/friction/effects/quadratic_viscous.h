#pragma once

#include <cmath>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune::effects {

// quadratic-viscous: a drag term c_q v |v| per branch, from churning and turbulent flow
// of the lubricant at high speed, beside the linear viscous sigma v of eq. (25).
// Parameters: cq_pos, cq_neg [N*m*s^2/rad^2].
struct QuadraticViscous {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static T Add(const T* p, const StribeckTerms<T>& terms, double speed) {
    return p[terms.branch] * (speed * std::abs(speed));
  }
};

}  // namespace frictune::effects
