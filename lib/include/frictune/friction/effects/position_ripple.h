#pragma once

#include <cmath>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"

namespace frictune::effects {

// position-ripple: a torque periodic in the joint angle x, from cogging, gear-mesh
// stiffness or an eccentric bearing, with K harmonics of the period P:
//   sum_k=1..K [ a_k sin(2 pi k x / P) + b_k cos(2 pi k x / P) ].
// P is found from the data (identify/position_period.h) and refined within a narrow box.
// Parameters: ripple_period [rad], ripple_a1, ripple_b1, ..., ripple_aK, ripple_bK [N*m].
struct PositionRipple {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);
  static int ParameterCount(const Effect& effect) { return 1 + 2 * effect.harmonics; }

  template <typename T>
  static T Add(const T* p, const Effect& effect, const FrictionSample& sample) {
    using std::cos;
    using std::sin;
    const T phase = (2.0 * M_PI * sample.position) / p[0];
    T torque(0.0);
    for (int k = 1; k <= effect.harmonics; ++k) {
      torque += p[2 * k - 1] * sin(double(k) * phase) + p[2 * k] * cos(double(k) * phase);
    }
    return torque;
  }
};

}  // namespace frictune::effects
