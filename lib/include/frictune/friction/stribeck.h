#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/parameter_layout.h"

namespace frictune {

// The base model of every friction model: the asymmetric Stribeck model, paper eq. (25),
// with its parameter vector in the order of eq. (27):
//   x = [Fc_pos, Fs_pos, vs_pos, sigma_pos, Fc_neg, Fs_neg, vs_neg, sigma_neg].
//
// Sign convention (docs/method.md): each branch is
//   T_f(v) = sgn(v) [Fc + (Fs - Fc) exp(-(|v| / vs)^2)] + sigma v,
// with Fc and Fs magnitudes (>= 0) and the branch chosen by the sign of v. Eq. (25) as
// typeset puts sgn on the Stribeck term only, which leaves the negative branch's Coulomb
// term positive: friction would then push a joint moving backwards. The form above keeps
// friction opposing motion on both branches and reproduces the paper's Table 2 curve.
//
// StribeckParameters is the typed view of these eight; a FrictionModel (friction_model.h)
// holds them first in its parameter vector, followed by its effects' parameters.
struct StribeckParameters {
  static constexpr int kSize = 8;
  static constexpr int kPerBranch = 4;
  enum Index {
    kFcPos = 0,  // Coulomb torque, positive branch [N*m], >= 0
    kFsPos,      // static (breakaway) torque, positive branch [N*m], >= 0
    kVsPos,      // Stribeck speed, positive branch [rad/s], > 0
    kSigmaPos,   // viscous coefficient, positive branch [N*m*s/rad]
    kFcNeg,      // Coulomb torque, negative branch [N*m], >= 0
    kFsNeg,      // static torque, negative branch [N*m], >= 0
    kVsNeg,      // Stribeck speed, negative branch [rad/s], > 0
    kSigmaNeg,   // viscous coefficient, negative branch [N*m*s/rad]
  };

  std::array<double, kSize> values{};

  double& operator[](int i) { return values[i]; }
  double operator[](int i) const { return values[i]; }
  const double* data() const { return values.data(); }
  double* data() { return values.data(); }

  // The paper's identification result, Table 2.
  static StribeckParameters PaperTable2();
};

// The eight base parameters with bounds scaled to the data. With tau = max |torque|,
// v_max = max |speed| and v_min = min |speed|:
//   Fc, Fs in [0, 2 tau]     vs in [v_min / 10, 2 v_max] (log scale)     sigma in [0, 2 tau / v_max]
std::vector<ParameterSpec> StribeckParameterSpecs(const DataScale& scale);

// One branch's Stribeck coefficients at one sample, as the base parameters give them and
// as effects change them (temperature, load, exponent) before the torque is formed.
template <typename T>
struct StribeckTerms {
  int branch = 0;          // 0 positive speed, 1 negative
  double direction = 1.0;  // sgn(v)
  T coulomb, breakaway, stribeck_speed, viscous;  // Fc, Fs, vs, sigma of the branch
  bool shaped = false;     // true once an exponent replaces the paper's 2
  T exponent;              // delta of exp(-(|v|/vs)^delta), read when shaped
};

// The branch of speed v (> 0: positive) with its four parameters from x (eq. (27) order).
template <typename T>
StribeckTerms<T> StribeckBranch(const T* x, double speed) {
  StribeckTerms<T> terms;
  terms.branch = speed > 0.0 ? 0 : 1;
  terms.direction = speed > 0.0 ? 1.0 : -1.0;
  const T* p = x + StribeckParameters::kPerBranch * terms.branch;
  terms.coulomb = p[0];
  terms.breakaway = p[1];
  terms.stribeck_speed = p[2];
  terms.viscous = p[3];
  return terms;
}

// exp(-x) for x >= 0 (a double or a Jet). Beyond x = 746 it is exactly zero in double
// (below half the smallest subnormal), value and derivatives, and returns that zero
// without calling exp, whose underflow takes libm's slow path that reports it: a
// Stribeck term at speeds far above vs and a LuGre bristle settled within a sample
// reach it at every row.
template <typename T>
T ExpOfMinus(const T& x) {
  using std::exp;
  constexpr double kUnderflow = 746.0;
  return x > kUnderflow ? T(0.0) : exp(-x);
}

// The Stribeck curve's magnitude g(v) = Fc + (Fs - Fc) exp(-(|v|/vs)^delta) [N*m]: the
// steady sliding friction without the viscous term, eq. (25).
template <typename T>
T StribeckMagnitude(const StribeckTerms<T>& terms, double speed) {
  using std::pow;
  const T ratio = T(std::abs(speed)) / terms.stribeck_speed;
  const T shape = terms.shaped ? pow(ratio, terms.exponent) : ratio * ratio;
  return terms.coulomb + (terms.breakaway - terms.coulomb) * ExpOfMinus(shape);
}

// Steady-state friction torque [N*m] of eq. (25): sgn(v) g(v) + sigma v.
template <typename T>
T SteadyStribeckTorque(const StribeckTerms<T>& terms, double speed) {
  return terms.direction * StribeckMagnitude(terms, speed) + terms.viscous * speed;
}

}  // namespace frictune
