#pragma once

#include <array>
#include <cmath>
#include <string>

namespace frictune {

// The asymmetric Stribeck friction model, paper eq. (25), with its parameter vector in
// the order of eq. (27):
//   x = [Fc_pos, Fs_pos, vs_pos, sigma_pos, Fc_neg, Fs_neg, vs_neg, sigma_neg].
//
// Sign convention (docs/method.md): each branch is
//   T_f(v) = sgn(v) [Fc + (Fs - Fc) exp(-(v / vs)^2)] + sigma v,
// with Fc and Fs magnitudes (>= 0) and the branch chosen by the sign of v. Eq. (25) as
// typeset puts sgn on the Stribeck term only, which leaves the negative branch's Coulomb
// term positive: friction would then push a joint moving backwards. The form above keeps
// friction opposing motion on both branches and reproduces the paper's Table 2 curve.
struct StribeckParameters {
  static constexpr int kSize = 8;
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

  // Parameter names as in the JSON and CSV contracts, and their SI units.
  static const std::array<std::string, kSize>& Names();
  static const std::array<std::string, kSize>& Units();
  // Index of a parameter by name; throws std::invalid_argument for an unknown name.
  static int IndexOf(const std::string& name);
  // True for vs_pos and vs_neg, the Stribeck speeds: > 0, and spanning decades.
  static constexpr bool IsStribeckSpeed(int i) { return i == kVsPos || i == kVsNeg; }
};

// Friction torque [N*m] at joint speed `speed` [rad/s], eq. (25) in the sign convention
// above. `x` holds the eight parameters of eq. (27). T may be double or a Ceres Jet; the
// speed is data. At exactly zero speed the model returns 0 (no steady speed, no steady
// friction; the simulator handles sticking itself).
template <typename T>
T StribeckTorque(const T* x, double speed) {
  using std::exp;
  if (speed == 0.0) return T(0.0);
  const int b = speed > 0.0 ? 0 : 4;
  const double direction = speed > 0.0 ? 1.0 : -1.0;
  const T ratio = T(speed) / x[b + 2];
  return direction * (x[b] + (x[b + 1] - x[b]) * exp(-(ratio * ratio))) + x[b + 3] * speed;
}

}  // namespace frictune
