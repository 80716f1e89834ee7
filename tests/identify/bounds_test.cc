#include "frictune/identify/bounds.h"

#include <gtest/gtest.h>

#include "frictune/identify/model_data.h"

namespace frictune {
namespace {

Measurements Sweep(double torque_scale, double speed_scale) {
  Measurements data;
  data.speed = {-2 * speed_scale, -0.1 * speed_scale, 0.1 * speed_scale, 2 * speed_scale};
  data.torque = {-torque_scale, -0.5 * torque_scale, 0.5 * torque_scale, torque_scale};
  return data;
}

ParameterBounds BaseBounds(const Measurements& data, const std::vector<std::string>& set = {}) {
  return DefaultBounds(FrictionModel(), ScaleOf(data), set);
}

TEST(DefaultBounds, ScaleWithTheData) {
  for (double torque_scale : {3e-3, 10.0}) {
    const ParameterBounds bounds = BaseBounds(Sweep(torque_scale, 1.0));
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kFcPos], 2 * torque_scale);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kFsNeg], 2 * torque_scale);
    EXPECT_DOUBLE_EQ(bounds.lower[StribeckParameters::kVsPos], 0.01);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kVsNeg], 4.0);
    EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kSigmaPos], torque_scale);
  }
}

TEST(DefaultBounds, EffectBoundsScaleWithTheData) {
  const FrictionModel model(ParseEffectList("quadratic-viscous"));
  const ParameterBounds bounds = DefaultBounds(model, ScaleOf(Sweep(10.0, 1.0)));
  ASSERT_EQ(bounds.upper.size(), 10u);
  // cq in [-2 tau / v_max^2, 2 tau / v_max^2] = [-5, 5] for tau = 10, v_max = 2.
  EXPECT_DOUBLE_EQ(bounds.lower[8], -5.0);
  EXPECT_DOUBLE_EQ(bounds.upper[9], 5.0);
}

TEST(DefaultBounds, AnAssignmentSetsOneParameter) {
  const ParameterBounds bounds = BaseBounds(Sweep(1.0, 1.0), {"vs_neg=0.05:3.5"});
  EXPECT_DOUBLE_EQ(bounds.lower[StribeckParameters::kVsNeg], 0.05);
  EXPECT_DOUBLE_EQ(bounds.upper[StribeckParameters::kVsNeg], 3.5);
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"vs_neg=0.05"}), std::invalid_argument);
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"speed=0:1"}), std::invalid_argument);
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"Fc_pos=a:1"}), std::invalid_argument);
  // An effect's parameter is unknown to a model without the effect.
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"cq_pos=0:1"}), std::invalid_argument);
}

TEST(DefaultBounds, ValidationNamesTheOffendingParameter) {
  try {
    BaseBounds(Sweep(1.0, 1.0), {"vs_pos=0:1"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "'vs_pos=0:1': lower bound of vs_pos must be > 0 (Stribeck speed, positive "
              "branch, searched on a log scale), while 0 was given");
  }
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"Fs_neg=2:1"}), std::invalid_argument);
  EXPECT_THROW(BaseBounds(Sweep(1.0, 1.0), {"Fc_neg=-1:1"}), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
