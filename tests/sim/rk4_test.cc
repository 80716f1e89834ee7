#include "frictune/sim/rk4.h"

#include <gtest/gtest.h>

#include <cmath>

#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace frictune {
namespace {

TEST(Rk4, IsExactForACubicInTime) {
  // x' = 3 t^2 + 2 t: RK4 integrates polynomials of degree <= 3 in t exactly.
  auto f = [](double t, const std::array<double, 1>&) { return std::array<double, 1>{3 * t * t + 2 * t}; };
  std::array<double, 1> x{1.0};
  for (int i = 0; i < 10; ++i) x = Rk4Step<1>(f, 0.1 * i, x, 0.1);
  EXPECT_NEAR(x[0], 1.0 + 1.0 + 1.0, 1e-13);
}

// The plant with friction off and a sinusoidal disturbance (smooth in t and state): the
// global error at t = 2 s must fall by 2^4 = 16 each time the step halves. The
// reference is the same integrator at a 64 times finer step, whose own error is 16^-6 of
// the coarsest one's.
TEST(Rk4, PlantShowsFourthOrderConvergence) {
  SimulationConfig config;
  config.friction_model = "none";
  config.disturbance.kind = "sinusoid";
  config.equilibrator.stroke = 0.3;  // stay inside the stroke: no kink in T_R
  const Manipulator plant = MakePlant(config);
  // Nearly balances gravity less the gas spring, so the arm swings about horizontal.
  const double kHoldingCurrent = -0.146;
  const Disturbance disturbance(config.disturbance, 1);
  const Simulator simulator(plant, disturbance, config.reference, config.control);
  auto f = [&](double t, const Simulator::State& x) { return simulator.Derivative(t, x, kHoldingCurrent); };
  auto integrate = [&](double h) {
    Simulator::State x{0.1, -0.2};
    const int steps = static_cast<int>(std::lround(2.0 / h));
    for (int i = 0; i < steps; ++i) x = Rk4Step<2>(f, i * h, x, h);
    return x[0];
  };
  const double reference = integrate(0.1 / 64);
  const double e1 = std::abs(integrate(0.1) - reference);
  const double e2 = std::abs(integrate(0.05) - reference);
  const double e3 = std::abs(integrate(0.025) - reference);
  ASSERT_GT(e3, 1e-13);  // well above round-off, so the ratios mean something
  EXPECT_NEAR(e1 / e2, 16.0, 1.5);
  EXPECT_NEAR(e2 / e3, 16.0, 1.5);
}

}  // namespace
}  // namespace frictune
