#include "frictune/plant/equilibrator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

// Table 1 with the default lever: p0 S = 0.35e6 * 6.8e-5 = 23.8 N at neutral.
TEST(Equilibrator, TorqueAtNeutralIsLeverTimesInitialForce) {
  const Equilibrator spring{EquilibratorParameters{}};
  EXPECT_NEAR(spring.Force(0.0), 23.8, 1e-12);
  EXPECT_NEAR(spring.Torque(0.0), 0.15 * 23.8, 1e-12);
}

// Worked by hand from eq. (4): at theta = 0.2 rad, dL = 0.03 m, dV = 2.04e-6 m^3,
// V0 / (V0 - dV) = 7.654 / 7.45 = 1.0273826, ^1.2 = 1.0329, T_R = 0.15 * 23.8 * 1.0329.
TEST(Equilibrator, CompressionRaisesTheTorquePolytropically) {
  const Equilibrator spring{EquilibratorParameters{}};
  const double ratio = 7.654e-5 / (7.654e-5 - 0.03 * 6.8e-5);
  EXPECT_NEAR(ratio, 1.0273826, 1e-7);
  EXPECT_NEAR(spring.Torque(0.2), 0.15 * 23.8 * std::pow(ratio, 1.2), 1e-12);
  EXPECT_GT(spring.Torque(0.2), spring.Torque(0.0));
  EXPECT_LT(spring.Torque(-0.2), spring.Torque(0.0));
}

// The energy must be the torque's integral, or the plant would not conserve energy.
TEST(Equilibrator, PotentialEnergyDifferentiatesToTheTorqueInsideAndBeyondTheStroke) {
  const Equilibrator spring{EquilibratorParameters{}};
  const double h = 1e-6;
  for (double angle : {-0.5, -0.2, 0.0, 0.1, 0.3, 0.6}) {
    const double slope = (spring.PotentialEnergy(angle + h) - spring.PotentialEnergy(angle - h)) / (2 * h);
    EXPECT_NEAR(slope, spring.Torque(angle), 1e-6 * spring.Torque(angle)) << angle;
  }
}

TEST(Equilibrator, StopKeepsTheForceFiniteAtAnyAngle) {
  const Equilibrator spring{EquilibratorParameters{}};
  EXPECT_EQ(spring.PistonDisplacement(100.0), 0.05);
  EXPECT_TRUE(std::isfinite(spring.Torque(1e6)));
  EXPECT_EQ(spring.Torque(1e6), spring.Torque(0.05 / 0.15));
}

TEST(Equilibrator, RejectsAStrokeThatWouldEmptyTheGasVolume) {
  EquilibratorParameters p;
  p.stroke = 1.0;  // 1.0 * 6.8e-5 m^3 is most of V0
  try {
    Equilibrator spring(p);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("equilibrator.stroke"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("1 was given"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace frictune
