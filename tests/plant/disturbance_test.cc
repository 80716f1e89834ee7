#include "frictune/plant/disturbance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

DisturbanceParameters Kind(const std::string& kind) {
  DisturbanceParameters p;
  p.kind = kind;
  return p;
}

TEST(Disturbance, NoneIsZeroAndStepAndSineFollowTheirFormulas) {
  EXPECT_EQ(Disturbance(Kind("none"), 1).Torque(7.0), 0.0);
  const Disturbance step(Kind("step"), 1);
  EXPECT_EQ(step.Torque(4.999), 0.0);
  EXPECT_EQ(step.Torque(5.0), 2.0);
  const Disturbance sine(Kind("sinusoid"), 1);
  EXPECT_NEAR(sine.Torque(0.5), std::sin(2 * M_PI * 0.5 * 0.5), 1e-12);
}

// The variance of a sum of 32 cosines of amplitude a is 32 a^2 / 2 = sd^2 when averaged
// over a window much longer than the slowest period; over 2000 s the slowest of 32
// uniform frequencies in (0, 5] Hz is very likely above 0.01 Hz (20 periods), which
// leaves a few percent of averaging error.
TEST(Disturbance, NoiseHasTheRequestedStandardDeviationAndIsReproducible) {
  const Disturbance noise(Kind("noise"), 5);
  double sum = 0.0, squares = 0.0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double value = noise.Torque(i * 0.005);
    sum += value;
    squares += value * value;
  }
  const double mean = sum / n;
  EXPECT_NEAR(std::sqrt(squares / n - mean * mean), 0.5, 0.05);
  EXPECT_EQ(noise.Torque(1.234), Disturbance(Kind("noise"), 5).Torque(1.234));
  EXPECT_NE(noise.Torque(1.234), Disturbance(Kind("noise"), 6).Torque(1.234));
}

TEST(Disturbance, SumAddsTheThreeComponents) {
  const double t = 6.1;
  EXPECT_NEAR(Disturbance(Kind("sum"), 3).Torque(t),
              Disturbance(Kind("step"), 3).Torque(t) + Disturbance(Kind("sinusoid"), 3).Torque(t) +
                  Disturbance(Kind("noise"), 3).Torque(t),
              1e-12);
}

TEST(Disturbance, RejectsAnUnknownKindAndANegativeAmplitude) {
  EXPECT_THROW(Disturbance(Kind("gust"), 1), std::invalid_argument);
  DisturbanceParameters p;
  p.noise_sd = -1.0;
  EXPECT_THROW(Disturbance(p, 1), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
