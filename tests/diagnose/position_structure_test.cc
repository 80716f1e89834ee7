#include "frictune/diagnose/position_structure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace frictune {
namespace {

TEST(PositionPeriodicity, FindsARippleOfHalfTheNoiseAndItsPeriod) {
  std::mt19937_64 random(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> where(0.0, 6.0);
  std::vector<double> x(3000), r(3000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = where(random);
    r[i] = 0.5 * std::sin(2.0 * M_PI * x[i] / 0.4) + noise(random);
  }
  const PositionStructure p = TestPositionPeriodicity(x, r, 199, 1.0, 1);
  EXPECT_NEAR(p.period, 0.4, 0.008);
  EXPECT_NEAR(p.amplitude, 0.5, 0.1);
  EXPECT_EQ(p.shuffles, 199);
  EXPECT_DOUBLE_EQ(p.p_value, 1.0 / 200.0);  // no shuffle explains as much
}

TEST(PositionPeriodicity, NoiseGivesAUniformPValue) {
  // The permutation p-value is exact: about 10 % of 30 noise draws fall at or below 0.1.
  std::mt19937_64 random(12);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> where(0.0, 6.0);
  int rejected = 0;
  for (int draw = 0; draw < 30; ++draw) {
    std::vector<double> x(500), r(500);
    for (std::size_t i = 0; i < x.size(); ++i) {
      x[i] = where(random);
      r[i] = noise(random);
    }
    rejected += TestPositionPeriodicity(x, r, 39, 1.0, draw).p_value <= 0.1;
  }
  EXPECT_LE(rejected, 9);  // binomial(30, 0.1): mean 3, P(> 9) < 0.1 %
}

TEST(PositionPeriodicity, StopsEarlyOnceItCannotBeSignificant) {
  std::mt19937_64 random(13);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(500), r(500);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = 0.01 * i;
    r[i] = noise(random);
  }
  const PositionStructure p = TestPositionPeriodicity(x, r, 999, 0.01, 1);
  EXPECT_LT(p.shuffles, 999);
  EXPECT_GT(p.p_value, 0.01);
}

}  // namespace
}  // namespace frictune
