#include "frictune/sim/encoder.h"

#include <gtest/gtest.h>

#include <cmath>

namespace frictune {
namespace {

TEST(Encoder, ExactPassesTheStateThrough) {
  Encoder encoder(SensorSettings{}, 1e-3, 1);
  const Encoder::Reading reading = encoder.Read(0.123, -0.4);
  EXPECT_EQ(reading.angle, 0.123);
  EXPECT_EQ(reading.speed, -0.4);
}

// At a constant 0.2 rad/s the differentiated, filtered speed settles on the true speed;
// quantisation leaves at most one count per period of error before the filter, which
// the 5 ms filter averages over ~5 periods.
TEST(Encoder, DifferentiatedSpeedSettlesOnTheTrueSpeed) {
  SensorSettings settings;
  settings.kind = "encoder";
  Encoder encoder(settings, 1e-3, 1);
  Encoder::Reading reading{};
  for (int i = 0; i < 200; ++i) reading = encoder.Read(0.2 * i * 1e-3, 0.2);
  EXPECT_NEAR(reading.speed, 0.2, settings.resolution / 1e-3 / 5);
  EXPECT_LE(std::abs(reading.angle - 0.2 * 199e-3), settings.resolution);
}

TEST(Encoder, RejectsAnUnknownKind) {
  SensorSettings settings;
  settings.kind = "tachometer";
  EXPECT_THROW(Encoder(settings, 1e-3, 1), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
