#include "frictune/control/anftsm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/test_models.h"

namespace frictune {
namespace {

using testing::ErrorInput;
using testing::FrictionlessModel;

// Eq. (15) typed from the paper, term by term, with sat(s) and U-hat = 0.
double PaperCurrent(const NominalModel& model, double e, double de) {
  const double a1 = 2, a2 = 1.5, k1 = 200, k2 = 10, k = 5, eta = 0.1, delta = 0.05;
  const double sgn_de = de > 0 ? 1 : (de < 0 ? -1 : 0);
  const double s = e + k1 * std::abs(e) * e + k2 * std::pow(std::abs(de), a2) * sgn_de;
  const double sat = std::max(-1.0, std::min(1.0, s / delta));
  const double a = -1 / (k2 * a2) * std::pow(std::abs(de), 2 - a2) * sgn_de -
                   k1 * a1 / (k2 * a2) * std::pow(std::abs(e), a1 - 1) * std::pow(std::abs(de), 2 - a2) * sgn_de -
                   k * s - eta * sat;
  const Manipulator& m = model.model();
  return m.Inertia() / m.TorquePerAmpere() * (a - m.PassiveTorque(e, de) / m.Inertia());
}

TEST(Anftsm, CurrentIsEquation15) {
  const NominalModel model = FrictionlessModel();
  for (auto [e, de] : {std::pair{0.01, -0.2}, {-0.003, 0.05}, {0.02, 0.3}}) {
    AnftsmController controller(AnftsmSettings{}, model, 1e-3);
    EXPECT_NEAR(controller.Update(ErrorInput(e, de)).current, PaperCurrent(model, e, de), 1e-9) << e << " " << de;
  }
}

// TSM's eq. (7) has |e|^(q/p - 1) and blows up at e = 0, e' != 0; eq. (15) must not.
TEST(Anftsm, ControlIsFiniteAtZeroErrorWithMovingError) {
  const NominalModel model = FrictionlessModel();
  for (double de : {-1.0, -1e-9, 1e-300, 0.0, 1e-9, 0.4}) {
    AnftsmController controller(AnftsmSettings{}, model, 1e-3);
    const ControllerOutput out = controller.Update(ErrorInput(0.0, de));
    EXPECT_TRUE(std::isfinite(out.current)) << de;
    EXPECT_NEAR(out.current, PaperCurrent(model, 0.0, de), 1e-9) << de;
  }
  // A denormal error and a huge rate stay finite too.
  AnftsmController controller(AnftsmSettings{}, model, 1e-3);
  EXPECT_TRUE(std::isfinite(controller.Update(ErrorInput(std::numeric_limits<double>::denorm_min(), -50.0)).current));
}

// Eq. (14) by explicit Euler: U-hat(Ts) = Ts gamma k2 a2 |e'|^0.5 |s|.
TEST(Anftsm, EstimateFollowsEquation14AndStopsInsideTheDeadZone) {
  const NominalModel model = FrictionlessModel();
  AnftsmController controller(AnftsmSettings{}, model, 1e-3);
  const double de = -0.1;
  const double s = 10 * std::pow(0.1, 1.5) * -1;
  EXPECT_EQ(controller.Update(ErrorInput(0.0, de)).uncertainty_estimate, 0.0);
  const double expected = 1e-3 * 1e4 * 10 * 1.5 * std::sqrt(0.1) * std::abs(s);
  EXPECT_NEAR(controller.Update(ErrorInput(0.0, de)).uncertainty_estimate, expected, 1e-9);
  // |s| = 1e-4 < dead zone 5e-4: no change.
  const double frozen = controller.Update(ErrorInput(1e-4 / (1 + 200 * 1e-4), 0.0)).uncertainty_estimate;
  EXPECT_NEAR(controller.Update(ErrorInput(1e-4 / (1 + 200 * 1e-4), 0.0)).uncertainty_estimate, frozen, 0.0);
}

TEST(Anftsm, RejectsExponentsOutsideThePapersRanges) {
  AnftsmSettings settings;
  settings.a2 = 2.5;
  EXPECT_THROW(AnftsmController(settings, FrictionlessModel(), 1e-3), std::invalid_argument);
  settings = AnftsmSettings{};
  settings.a1 = 1.2;  // must exceed a2 = 1.5
  EXPECT_THROW(AnftsmController(settings, FrictionlessModel(), 1e-3), std::invalid_argument);
  settings = AnftsmSettings{};
  settings.switching.boundary_layer = 0.0;
  EXPECT_THROW(AnftsmController(settings, FrictionlessModel(), 1e-3), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
