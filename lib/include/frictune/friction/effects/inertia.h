#pragma once

#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"

namespace frictune::effects {

// inertia: J a, the torque that accelerates the joint's own inertia, present in a log
// that is not at steady speed (a sinusoid, a start-up). It uses the `acceleration` column,
// or the speed differentiated over `time` by a smoothing differentiator
// (data/differentiate.h). In the simulator the term is the plant's inertia, not friction.
// Parameter: inertia [kg*m^2].
struct Inertia {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static T Add(const T* p, const FrictionSample& sample) {
    return p[0] * sample.acceleration;
  }
};

}  // namespace frictune::effects
