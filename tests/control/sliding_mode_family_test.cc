// The comparison controllers: each law against its equation, and finite everywhere.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "frictune/control/nonsingular_terminal_sliding_mode.h"
#include "frictune/control/pid.h"
#include "frictune/control/sliding_mode.h"
#include "frictune/control/switching_function.h"
#include "frictune/control/terminal_sliding_mode.h"
#include "control/test_models.h"

namespace frictune {
namespace {

using testing::ErrorInput;
using testing::FrictionlessModel;

// The acceleration the current stands for, undoing the nominal model.
double Acceleration(const NominalModel& model, const ControllerInput& input, double current) {
  return model.model().Acceleration(input.angle, input.speed, current, 0.0);
}

TEST(SwitchingFunction, SatIsLinearInsideTheLayerAndSgnOutside) {
  SwitchingFunction sat;
  EXPECT_DOUBLE_EQ(sat(0.025), 0.5);
  EXPECT_EQ(sat(0.2), 1.0);
  EXPECT_EQ(sat(-0.2), -1.0);
  SwitchingFunction sgn{SwitchingFunction::Kind::kSign, 0.05};
  EXPECT_EQ(sgn(1e-12), 1.0);
  EXPECT_EQ(sgn(0.0), 0.0);
  EXPECT_EQ(SignedPower(-8.0, 1.0 / 3.0), -2.0);
  EXPECT_EQ(SignedPower(0.0, 0.5), 0.0);
}

TEST(SlidingMode, LawIsTheLinearSurfaceWithExponentialApproach) {
  const NominalModel model = FrictionlessModel();
  SlidingModeController controller(SlidingModeSettings{}, model);
  const ControllerInput input = ErrorInput(0.01, -0.02);
  const ControllerOutput out = controller.Update(input);
  const double s = -0.02 + 5 * 0.01;
  EXPECT_NEAR(out.sliding_variable, s, 1e-15);
  EXPECT_NEAR(Acceleration(model, input, out.current), -5 * -0.02 - 5 * s - 5.1 * (s / 0.05), 1e-9);
}

// Eq. (7) at e = 0 is singular; the floor keeps it finite and equal to the floored law.
TEST(TerminalSlidingMode, SingularTermIsFlooredAtZeroError) {
  const NominalModel model = FrictionlessModel();
  TerminalSlidingModeController controller(TerminalSlidingModeSettings{}, model);
  const ControllerInput input = ErrorInput(0.0, 0.1);
  const ControllerOutput out = controller.Update(input);
  ASSERT_TRUE(std::isfinite(out.current));
  const double ratio = 5.0 / 7.0;
  const double expected = -5 * ratio * std::pow(1e-4, ratio - 1) * 0.1 - 5.1 * std::min(1.0, 0.1 / 0.05);
  EXPECT_NEAR(Acceleration(model, input, out.current), expected, 1e-9);
  // A negative error never reaches pow with a negative base.
  EXPECT_TRUE(std::isfinite(controller.Update(ErrorInput(-0.01, 0.0)).sliding_variable));
}

TEST(NonsingularTerminalSlidingMode, LawHasOnlyPositiveExponents) {
  const NominalModel model = FrictionlessModel();
  NonsingularTerminalSlidingModeController controller(NonsingularTerminalSlidingModeSettings{}, model);
  for (double de : {-0.3, 0.0, 1e-12, 0.3}) {
    const ControllerInput input = ErrorInput(0.0, de);
    const ControllerOutput out = controller.Update(input);
    const double s = SignedPower(de, 5.0 / 3.0) / 5.0;
    EXPECT_NEAR(out.sliding_variable, s, 1e-15);
    const double expected = -5.0 * 3.0 / 5.0 * SignedPower(de, 2.0 - 5.0 / 3.0) - 5.1 * std::clamp(s / 0.05, -1.0, 1.0);
    EXPECT_NEAR(Acceleration(model, input, out.current), expected, 1e-9) << de;
  }
}

TEST(NonsingularTerminalSlidingMode, RejectsARatioOutsideOneToTwo) {
  NonsingularTerminalSlidingModeSettings settings;
  settings.p = 7;
  settings.q = 3;
  EXPECT_THROW(NonsingularTerminalSlidingModeController(settings, FrictionlessModel()), std::invalid_argument);
}

TEST(Pid, IntegratesTheErrorAndStopsWhileSaturated) {
  const NominalModel model = FrictionlessModel();
  PidController controller(PidSettings{}, model, 1e-3);
  const ControllerInput input = ErrorInput(0.01, 0.0);
  EXPECT_NEAR(Acceleration(model, input, controller.Update(input).current), -400 * 0.01, 1e-9);
  EXPECT_NEAR(Acceleration(model, input, controller.Update(input).current), -400 * 0.01 - 800 * 1e-5, 1e-9);

  const NominalModel tight = FrictionlessModel(0.1);
  PidController saturated(PidSettings{}, tight, 1e-3);
  const double first = saturated.Update(ErrorInput(1.0, 0.0)).current;
  EXPECT_EQ(first, -0.1);
  EXPECT_EQ(saturated.Update(ErrorInput(1e-6, 0.0)).current, tight.Current(1e-6, 0.0, -400 * 1e-6));
}

}  // namespace
}  // namespace frictune
