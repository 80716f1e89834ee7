#include "frictune/data/synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

namespace frictune {
namespace {

TEST(SpeedSweep, LogSpacedMagnitudesAndTheirNegatives) {
  const std::vector<double> speeds = ParseSpeedSweep("log:0.02:5:50");
  ASSERT_EQ(speeds.size(), 100u);
  EXPECT_DOUBLE_EQ(speeds.front(), -5.0);
  EXPECT_DOUBLE_EQ(speeds.back(), 5.0);
  EXPECT_NEAR(speeds[50], 0.02, 1e-15);
  EXPECT_NEAR(speeds[51] / speeds[50], std::pow(250.0, 1.0 / 49.0), 1e-12);
}

TEST(SpeedSweep, LinearAndListed) {
  EXPECT_EQ(ParseSpeedSweep("lin:1:3:3"), (std::vector<double>{-3, -2, -1, 1, 2, 3}));
  EXPECT_EQ(ParseSpeedSweep("0.5,-1,+2"), (std::vector<double>{-1, 0.5, 2}));
}

TEST(SpeedSweep, RejectsBadSpecifications) {
  EXPECT_THROW(ParseSpeedSweep("log:1:0.5:10"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedSweep("log:0:1:10"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedSweep("log:1:2"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedSweep("lin:1:2:2.5"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedSweep("1,0,2"), std::invalid_argument);
  EXPECT_THROW(ParseSpeedSweep("1,x"), std::invalid_argument);
}

TEST(GenerateSweep, NoiseFreeIsTheModelAndNoiseHasTheRequestedSpread) {
  const StribeckParameters p = StribeckParameters::PaperTable2();
  const std::vector<double> speeds = ParseSpeedSweep("log:0.02:5:2000");
  const Measurements exact = GenerateStribeckSweep(p, speeds, 0.0, 1);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_EQ(exact.torque[i], StribeckTorque(p.data(), speeds[i]));
  }
  const Measurements noisy = GenerateStribeckSweep(p, speeds, 0.05, 9);
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double e = noisy.torque[i] - exact.torque[i];
    sum += e;
    sum_sq += e * e;
  }
  const double n = static_cast<double>(speeds.size());
  // 4000 draws: the sample sd is within about 3 standard errors (0.05/sqrt(2n)) of 0.05.
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.05, 3 * 0.05 / std::sqrt(2 * n));
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_EQ(GenerateStribeckSweep(p, speeds, 0.05, 9).torque, noisy.torque);
  EXPECT_THROW(GenerateStribeckSweep(p, speeds, -1.0, 9), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
