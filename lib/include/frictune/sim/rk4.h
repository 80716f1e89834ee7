#pragma once

#include <array>

namespace frictune {

// One classical fourth-order Runge-Kutta step of x' = f(t, x) for an N-state system.
template <int N, typename Derivative>
std::array<double, N> Rk4Step(const Derivative& f, double t, const std::array<double, N>& x,
                              double h) {
  auto shifted = [&x](const std::array<double, N>& slope, double scale) {
    std::array<double, N> y;
    for (int i = 0; i < N; ++i) y[i] = x[i] + scale * slope[i];
    return y;
  };
  const std::array<double, N> k1 = f(t, x);
  const std::array<double, N> k2 = f(t + 0.5 * h, shifted(k1, 0.5 * h));
  const std::array<double, N> k3 = f(t + 0.5 * h, shifted(k2, 0.5 * h));
  const std::array<double, N> k4 = f(t + h, shifted(k3, h));
  std::array<double, N> next;
  for (int i = 0; i < N; ++i) next[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  return next;
}

}  // namespace frictune
