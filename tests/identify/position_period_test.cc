#include "frictune/identify/position_period.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace frictune {
namespace {

// Positions over 0.64 rad (a sinusoid of 1 rad/s peak at 0.5 Hz sweeps that) and noise of
// 0.02 N*m, with `torque` of the position added.
template <typename Torque>
void Residuals(Torque torque, std::vector<double>* x, std::vector<double>* r) {
  std::mt19937_64 random(21);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> where(-0.32, 0.32);
  x->resize(2000);
  r->resize(2000);
  for (std::size_t i = 0; i < x->size(); ++i) {
    (*x)[i] = where(random);
    (*r)[i] = torque((*x)[i]) + noise(random);
  }
}

// A torque proportional to position, five times the ripple (inertia on a sinusoid, whose
// acceleration is -omega^2 times the position), leaves the ripple's period and amplitude.
// Without the line removed, its leakage peaks at the longest periods searched.
TEST(FindPositionPeriod, ATrendInPositionLeavesTheRipplesPeriod) {
  std::vector<double> x, r;
  Residuals([](double p) { return 3.0 * p + 0.2 * std::sin(2.0 * M_PI * p / 0.064); }, &x, &r);
  const PositionPeriodogram p = FindPositionPeriod(x, r);
  EXPECT_NEAR(p.period, 0.064, 0.001);
  EXPECT_NEAR(p.amplitude, 0.2, 0.02);
  EXPECT_GT(p.explained, 0.9);
}

// A straight line alone is no ripple: what the peak explains is the noise's share, as for
// noise alone (binned over 2,048 bins, about 1 % each at most).
TEST(FindPositionPeriod, AStraightLineIsNoRipple) {
  std::vector<double> x, r;
  Residuals([](double p) { return 3.0 * p; }, &x, &r);
  const PositionPeriodogram line = FindPositionPeriod(x, r);
  Residuals([](double) { return 0.0; }, &x, &r);
  const PositionPeriodogram noise = FindPositionPeriod(x, r);
  EXPECT_LT(line.explained, 0.02);
  EXPECT_NEAR(line.explained, noise.explained, 0.005);
  EXPECT_LT(line.amplitude, 0.01);
}

}  // namespace
}  // namespace frictune
