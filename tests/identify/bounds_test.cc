#include "frictune/identify/bounds.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

Measurements Sweep(double torque_scale, double speed_scale) {
  Measurements data;
  data.speed = {-2 * speed_scale, -0.1 * speed_scale, 0.1 * speed_scale, 2 * speed_scale};
  data.torque = {-torque_scale, -0.5 * torque_scale, 0.5 * torque_scale, torque_scale};
  return data;
}

TEST(StribeckBounds, DefaultsScaleWithTheData) {
  for (double torque_scale : {3e-3, 10.0}) {
    const StribeckBounds bounds = DefaultStribeckBounds(Sweep(torque_scale, 1.0));
    EXPECT_NO_THROW(bounds.Validate());
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kFcPos], 2 * torque_scale);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kFsNeg], 2 * torque_scale);
    EXPECT_DOUBLE_EQ(bounds.lower[StribeckParameters::kVsPos], 0.01);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kVsNeg], 4.0);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kSigmaPos], torque_scale);
  }
}

TEST(StribeckBounds, ApplySetsOneParameter) {
  StribeckBounds bounds = DefaultStribeckBounds(Sweep(1.0, 1.0));
  bounds.Apply("vs_neg=0.05:3.5");
  EXPECT_DOUBLE_EQ(bounds.lower[StribeckParameters::kVsNeg], 0.05);
  EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kVsNeg], 3.5);
  EXPECT_THROW(bounds.Apply("vs_neg=0.05"), std::invalid_argument);
  EXPECT_THROW(bounds.Apply("speed=0:1"), std::invalid_argument);
  EXPECT_THROW(bounds.Apply("Fc_pos=a:1"), std::invalid_argument);
}

TEST(StribeckBounds, ValidateNamesTheOffendingParameter) {
  StribeckBounds bounds = DefaultStribeckBounds(Sweep(1.0, 1.0));
  bounds.Apply("vs_pos=0:1");
  try {
    bounds.Validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "lower bound of vs_pos must be > 0 (a Stribeck speed), while 0 was given");
  }
  bounds = DefaultStribeckBounds(Sweep(1.0, 1.0));
  bounds.Apply("Fs_neg=2:1");
  EXPECT_THROW(bounds.Validate(), std::invalid_argument);
  bounds = DefaultStribeckBounds(Sweep(1.0, 1.0));
  bounds.Apply("Fc_neg=-1:1");
  EXPECT_THROW(bounds.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
