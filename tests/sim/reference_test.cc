#include "frictune/sim/reference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace frictune {
namespace {

// Central differences of the angle and speed must give the stated derivatives.
void ExpectConsistentDerivatives(const ReferenceSettings& reference, double t) {
  const double h = 1e-5;
  const ReferenceSample a = reference.At(t - h), b = reference.At(t), c = reference.At(t + h);
  EXPECT_NEAR((c.angle - a.angle) / (2 * h), b.speed, 1e-7) << reference.kind << " " << t;
  EXPECT_NEAR((c.speed - a.speed) / (2 * h), b.acceleration, 1e-6) << reference.kind << " " << t;
}

TEST(Reference, SinusoidIsThePapersAndItsDerivativesAgree) {
  const ReferenceSettings reference;
  EXPECT_NEAR(reference.At(1.0).angle, 0.1 * std::sin(1.0), 1e-15);
  for (double t : {0.3, 2.0, 7.7}) ExpectConsistentDerivatives(reference, t);
}

TEST(Reference, PointToPointStartsAndEndsAtRest) {
  ReferenceSettings reference;
  reference.kind = "point-to-point";
  reference.start_time = 1.0;
  reference.move_time = 2.0;
  EXPECT_EQ(reference.At(0.5).angle, 0.0);
  EXPECT_NEAR(reference.At(2.0).angle, 0.05, 1e-15);  // half-way by symmetry
  EXPECT_NEAR(reference.At(3.5).angle, 0.1, 1e-15);
  EXPECT_EQ(reference.At(3.0).speed, 0.0);
  for (double t : {1.3, 2.0, 2.9}) ExpectConsistentDerivatives(reference, t);
}

TEST(Reference, StepJumpsAtItsTime) {
  ReferenceSettings reference;
  reference.kind = "step";
  reference.start_time = 0.5;
  EXPECT_EQ(reference.At(0.49).angle, 0.0);
  EXPECT_EQ(reference.At(0.5).angle, 0.1);
  EXPECT_EQ(reference.At(0.7).speed, 0.0);
}

}  // namespace
}  // namespace frictune
