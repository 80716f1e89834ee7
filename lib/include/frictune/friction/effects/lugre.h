#pragma once

#include <cmath>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune::effects {

// The internal state of LuGre friction along a time-ordered log or a simulation.
template <typename T>
struct LugreState {
  bool started = false;
  double time = 0.0;  // of the last update [s]
  T z = T(0.0);       // mean bristle deflection [rad]
};

// lugre: LuGre dynamic friction (Canudas de Wit, Olsson, Astrom and Lischinsky, IEEE TAC
// 40(3), 1995). The contact is a bed of elastic bristles of mean deflection z:
//   dz/dt = v - sigma0 |v| z / g(v),   T_f = sigma0 z + sigma1 dz/dt + sigma v,
// with g(v) the Stribeck magnitude of the branch (stribeck.h, with the model's other
// effects) and sigma the base viscous coefficient (LuGre's sigma2). At steady speed
// z = sgn(v) g(v) / sigma0 and T_f is eq. (25); near reversals the bristles give
// presliding (a spring of stiffness sigma0) and hysteresis.
// Between samples v is held, and z follows the exact solution of its linear ODE,
//   z(t + h) = z_ss + (z(t) - z_ss) exp(-sigma0 |v| h / g),
// which is stable for any step and any stiffness. The first sample starts at steady state.
// Parameters: sigma0 [N*m/rad], sigma1 [N*m*s/rad].
struct Lugre {
  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static T Torque(const T* p, const StribeckTerms<T>& terms, const FrictionSample& sample,
                  LugreState<T>* state) {
    const double v = sample.speed;
    const T& sigma0 = p[0];
    const T& sigma1 = p[1];
    const T g = StribeckMagnitude(terms, v);
    const T rate = sigma0 * std::abs(v) / g;  // 1 / time constant of z [1/s]
    const T steady = terms.direction * g / sigma0;
    T z = steady;
    if (state && state->started && v != 0.0) {
      z = steady + (state->z - steady) * ExpOfMinus(rate * (sample.time - state->time));
    } else if (state && state->started) {
      z = state->z;  // at rest the bristles hold their deflection
    }
    if (state) {
      state->started = true;
      state->time = sample.time;
      state->z = z;
    }
    const T z_rate = v - rate * z;
    return sigma0 * z + sigma1 * z_rate + terms.viscous * v;
  }
};

}  // namespace frictune::effects
