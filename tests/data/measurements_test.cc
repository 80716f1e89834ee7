#include "frictune/data/measurements.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

TEST(Measurements, ScalesOfTorqueAndSpeed) {
  Measurements data;
  data.speed = {-2.0, 0.5, 4.0};
  data.torque = {-3.0, 1.0, 2.0};
  EXPECT_EQ(data.CountPositive(), 2u);
  EXPECT_EQ(data.CountNegative(), 1u);
  EXPECT_DOUBLE_EQ(data.MaxAbsTorque(), 3.0);
  EXPECT_DOUBLE_EQ(data.MeanAbsTorque(), 2.0);  // (3 + 1 + 2) / 3
  EXPECT_DOUBLE_EQ(data.MinAbsSpeed(), 0.5);
  EXPECT_DOUBLE_EQ(data.MaxAbsSpeed(), 4.0);
  EXPECT_DOUBLE_EQ(Measurements{}.MeanAbsTorque(), 0.0);
}

}  // namespace
}  // namespace frictune
