#include "frictune/plant/joint_friction.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace frictune {
namespace {

double Table2(double v) {
  return testing::BaseTorque(StribeckParameters::PaperTable2().data(), v);
}

TEST(JointFriction, IsTheStribeckModelOutsideTheBand) {
  const JointFriction friction;
  for (double v : {-2.0, -0.3, -0.005, 0.005, 0.1, 1.5}) {
    EXPECT_EQ(friction.Torque(0.0, v), Table2(v)) << v;
  }
}

TEST(JointFriction, IsContinuousAndLinearThroughZeroSpeed) {
  const JointFriction friction;
  const double band = friction.zero_speed_band;
  EXPECT_EQ(friction.Torque(0.0, 0.0), 0.0);
  // Half-way into the band, half the model's value at its edge.
  EXPECT_NEAR(friction.Torque(0.0, 0.5 * band), 0.5 * Table2(band), 1e-12);
  EXPECT_NEAR(friction.Torque(0.0, -0.5 * band), 0.5 * Table2(-band), 1e-12);
  EXPECT_NEAR(friction.Torque(0.0, band * (1 - 1e-12)), friction.Torque(0.0, band), 1e-9);
}

TEST(JointFriction, StictionSlopeIsTheSteeperBranchOverTheBand) {
  const JointFriction friction;
  const double expected = std::abs(Table2(-0.005)) / 0.005;
  // Table 2: the negative branch holds more near zero (Fs_neg 6.21 > Fs_pos 6.01).
  EXPECT_NEAR(friction.StictionSlope(), expected, 1e-9);
}

TEST(JointFriction, DisabledFrictionIsZero) {
  JointFriction friction;
  friction.enabled = false;
  EXPECT_EQ(friction.Torque(0.0, 0.7), 0.0);
  EXPECT_EQ(friction.StictionSlope(), 0.0);
}

// The plant evaluates the composed model: here Table 2 plus a ripple of 0.2 N*m with a
// period of 0.5 rad, read at the joint's angle.
TEST(JointFriction, ReadsTheAngleForAPositionRipple) {
  JointFriction friction;
  friction.model.model = FrictionModel(ParseEffectList("position-ripple:harmonics=1"));
  friction.model.params.insert(friction.model.params.end(), {0.5, 0.2, 0.0});
  EXPECT_NEAR(friction.Torque(0.125, 1.0), Table2(1.0) + 0.2, 1e-12);
  EXPECT_NEAR(friction.Torque(0.375, 1.0), Table2(1.0) - 0.2, 1e-12);
  friction.model.params.pop_back();
  EXPECT_THROW(friction.Validate(), std::invalid_argument);
}

// LuGre's bristles: from rest, a small steady speed deflects them towards
// z_ss = g(v) / sigma0, and the torque rises from 0 to the Stribeck curve's value (the
// exact solution of dz/dt = v - sigma0 |v| z / g).
TEST(JointFriction, LugreStateRisesToTheSteadyStateWhenAdvanced) {
  JointFriction friction;
  friction.model.model = FrictionModel(ParseEffectList("lugre"));
  const double sigma0 = 1e4, sigma1 = 0.0;
  friction.model.params.insert(friction.model.params.end(), {sigma0, sigma1});
  FrictionState<double> state;
  state.started = true;  // at rest, undeflected
  const double v = 0.01;
  double previous = friction.Torque(0.0, v, &state);
  // z = 0: the bristles carry nothing yet, the viscous term alone acts.
  EXPECT_NEAR(previous, 0.946 * v, 1e-12);
  for (int k = 1; k <= 2000; ++k) {
    friction.Advance(k * 1e-3, 0.0, v, &state);
    const double now = friction.Torque(0.0, v, &state);
    EXPECT_GE(now, previous - 1e-12);
    previous = now;
  }
  EXPECT_NEAR(previous, Table2(v), 1e-6 * Table2(v));
}

}  // namespace
}  // namespace frictune
