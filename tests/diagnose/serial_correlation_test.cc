#include "frictune/diagnose/serial_correlation.h"

#include <gtest/gtest.h>

#include <random>

namespace frictune {
namespace {

TEST(LjungBox, WhiteNoiseIsRejectedAtTheNominalRate) {
  std::mt19937_64 random(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  int rejected = 0;
  for (int draw = 0; draw < 400; ++draw) {
    std::vector<double> r(500);
    for (double& x : r) x = noise(random);
    rejected += LjungBox(r).p_value < 0.05;
  }
  // 20 expected; the chi^2 approximation is good at N = 500.
  EXPECT_GE(rejected, 8);
  EXPECT_LE(rejected, 34);
}

TEST(LjungBox, FindsAnAutoregressiveResidualAndItsLagOneCorrelation) {
  std::mt19937_64 random(4);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> r(2000);
  double x = 0.0;
  for (double& value : r) value = x = 0.5 * x + noise(random);
  const SerialCorrelation lb = LjungBox(r);
  EXPECT_EQ(lb.lags, 20);
  EXPECT_NEAR(lb.lag1, 0.5, 0.05);
  EXPECT_LT(lb.p_value, 1e-12);
}

TEST(LjungBox, TooFewResidualsAreNotTested) {
  EXPECT_EQ(LjungBox({1, 2, 3}).p_value, 1.0);
  EXPECT_EQ(LjungBox(std::vector<double>(50, 2.0)).p_value, 1.0);
}

}  // namespace
}  // namespace frictune
