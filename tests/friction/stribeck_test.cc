#include "frictune/friction/stribeck.h"

#include <gtest/gtest.h>

#include <cmath>

namespace frictune {
namespace {

const StribeckParameters kTable2 = StribeckParameters::PaperTable2();

// Values worked by hand from eq. (25) in the sign convention of stribeck.h, e.g. at
// v = 0.5: (0.5/0.366)^2 = 1.866284, exp(-1.866284) = 0.154690,
// 7.2401 + (6.0127 - 7.2401) * 0.154690 + 0.946 * 0.5 = 7.523224.
TEST(Stribeck, MatchesHandComputedValuesOnBothBranches) {
  EXPECT_NEAR(StribeckTorque(kTable2.data(), 0.5), 7.523224434660001, 1e-12);
  EXPECT_NEAR(StribeckTorque(kTable2.data(), -0.5), -6.263823124596881, 1e-12);
  EXPECT_NEAR(StribeckTorque(kTable2.data(), -3.0), -5.726705968283053, 1e-12);
  // Far from zero the Stribeck term has vanished: Fc + sigma v exactly.
  EXPECT_NEAR(StribeckTorque(kTable2.data(), 2.0), 7.2401 + 0.946 * 2.0, 1e-12);
}

TEST(Stribeck, TendsToTheStaticTorqueNearZeroSpeed) {
  EXPECT_NEAR(StribeckTorque(kTable2.data(), 1e-9), 6.0127, 1e-8);
  EXPECT_NEAR(StribeckTorque(kTable2.data(), -1e-9), -6.2149, 1e-8);
  EXPECT_EQ(StribeckTorque(kTable2.data(), 0.0), 0.0);
}

TEST(Stribeck, OpposesMotionOnBothBranches) {
  for (double v = 0.01; v < 10.0; v *= 1.5) {
    EXPECT_GT(StribeckTorque(kTable2.data(), v), 0.0) << v;
    EXPECT_LT(StribeckTorque(kTable2.data(), -v), 0.0) << v;
  }
}

TEST(Stribeck, BranchesAreIndependent) {
  StribeckParameters changed = kTable2;
  changed[StribeckParameters::kFcNeg] = 100.0;
  EXPECT_EQ(StribeckTorque(changed.data(), 0.7), StribeckTorque(kTable2.data(), 0.7));
  EXPECT_NE(StribeckTorque(changed.data(), -0.7), StribeckTorque(kTable2.data(), -0.7));
}

TEST(Stribeck, NamesFollowEquation27) {
  EXPECT_EQ(StribeckParameters::Names()[0], "Fc_pos");
  EXPECT_EQ(StribeckParameters::Names()[7], "sigma_neg");
  EXPECT_EQ(StribeckParameters::IndexOf("vs_neg"), StribeckParameters::kVsNeg);
  EXPECT_THROW(StribeckParameters::IndexOf("Fc"), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
