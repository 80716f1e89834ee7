#include "frictune/plant/manipulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frictune/sim/rk4.h"

namespace frictune {
namespace {

Manipulator Plant(bool friction_on, double payload = 0.5) {
  ManipulatorParameters p;
  p.payload = payload;
  JointFriction friction;
  friction.enabled = friction_on;
  return Manipulator(p, Drive{}, EquilibratorParameters{}, friction);
}

// J = 630^2 * 6.5e-6 + 0.144 + 0.5 * 0.6^2 = 2.57985 + 0.144 + 0.18.
TEST(Manipulator, InertiaAndGravityFollowTheStatedGeometry) {
  const Manipulator plant = Plant(true);
  EXPECT_NEAR(plant.Inertia(), 2.90385, 1e-12);
  EXPECT_NEAR(plant.GravityTorque(0.0), 9.81 * (1.2 * 0.3 + 0.5 * 0.6), 1e-12);
  EXPECT_NEAR(plant.TorquePerAmpere(), 630 * 0.9 * 0.035, 1e-12);
}

TEST(Manipulator, CurrentForInvertsTheDynamics) {
  const Manipulator plant = Plant(true);
  for (double speed : {-0.3, 0.0, 0.002, 0.8}) {
    const double current = plant.CurrentFor(0.05, speed, 1.7);
    EXPECT_NEAR(plant.Acceleration(0.05, speed, current, 0.0), 1.7, 1e-12) << speed;
  }
}

// With no current, friction or disturbance the plant is conservative: the energy of
// Energy() must stay put up to RK4's truncation error, O(h^4) per unit time, which is
// ~1e-10 relative at h = 1 ms for this slow (~0.3 Hz) swing.
TEST(Manipulator, ConservesEnergyWithoutControlFrictionAndDisturbance) {
  const Manipulator plant = Plant(false);
  auto f = [&plant](double, const std::array<double, 2>& x) {
    return std::array<double, 2>{x[1], plant.Acceleration(x[0], x[1], 0.0, 0.0)};
  };
  std::array<double, 2> x{0.25, 0.0};
  const double initial = plant.Energy(x[0], x[1]);
  double largest_kinetic = 0.0, worst = 0.0;
  const double h = 1e-3;
  for (int i = 0; i < 10000; ++i) {
    x = Rk4Step<2>(f, i * h, x, h);
    largest_kinetic = std::max(largest_kinetic, 0.5 * plant.Inertia() * x[1] * x[1]);
    worst = std::max(worst, std::abs(plant.Energy(x[0], x[1]) - initial));
  }
  // The swing exchanges this much energy; relative to it the drift must be below 1e-6.
  ASSERT_GT(largest_kinetic, 0.1);
  EXPECT_LT(worst / largest_kinetic, 1e-6);
}

TEST(Manipulator, RejectsANegativeMassNamingTheKey) {
  ManipulatorParameters p;
  p.arm_mass = -2.0;
  try {
    Manipulator(p, Drive{}, EquilibratorParameters{}, JointFriction{});
    FAIL() << "accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "plant.arm_mass must be >= 0, while -2 was given");
  }
}

}  // namespace
}  // namespace frictune
