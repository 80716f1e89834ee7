#include "frictune/plant/joint_friction.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

TEST(JointFriction, IsTheStribeckModelOutsideTheBand) {
  const JointFriction friction;
  for (double v : {-2.0, -0.3, -0.005, 0.005, 0.1, 1.5}) {
    EXPECT_EQ(friction.Torque(v), StribeckTorque(friction.parameters.data(), v)) << v;
  }
}

TEST(JointFriction, IsContinuousAndLinearThroughZeroSpeed) {
  const JointFriction friction;
  const double band = friction.zero_speed_band;
  EXPECT_EQ(friction.Torque(0.0), 0.0);
  // Half-way into the band, half the model's value at its edge.
  EXPECT_NEAR(friction.Torque(0.5 * band), 0.5 * StribeckTorque(friction.parameters.data(), band), 1e-12);
  EXPECT_NEAR(friction.Torque(-0.5 * band), 0.5 * StribeckTorque(friction.parameters.data(), -band), 1e-12);
  EXPECT_NEAR(friction.Torque(band * (1 - 1e-12)), friction.Torque(band), 1e-9);
}

TEST(JointFriction, StictionSlopeIsTheSteeperBranchOverTheBand) {
  const JointFriction friction;
  const double expected = std::abs(StribeckTorque(friction.parameters.data(), -0.005)) / 0.005;
  // Table 2: the negative branch holds more near zero (Fs_neg 6.21 > Fs_pos 6.01).
  EXPECT_NEAR(friction.StictionSlope(), expected, 1e-9);
}

TEST(JointFriction, DisabledFrictionIsZero) {
  JointFriction friction;
  friction.enabled = false;
  EXPECT_EQ(friction.Torque(0.7), 0.0);
  EXPECT_EQ(friction.StictionSlope(), 0.0);
}

}  // namespace
}  // namespace frictune
