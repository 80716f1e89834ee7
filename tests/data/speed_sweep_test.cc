#include "frictune/data/speed_sweep.h"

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

}  // namespace
}  // namespace frictune
