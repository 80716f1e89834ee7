#include "frictune/friction/stribeck.h"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "frictune/friction/friction_model.h"
#include "test_support.h"

namespace frictune {
namespace {

const StribeckParameters kTable2 = StribeckParameters::PaperTable2();

double Torque(const StribeckParameters& p, double speed) { return testing::BaseTorque(p.data(), speed); }

// Values worked by hand from eq. (25) in the sign convention of stribeck.h, e.g. at
// v = 0.5: (0.5/0.366)^2 = 1.866284, exp(-1.866284) = 0.154690,
// 7.2401 + (6.0127 - 7.2401) * 0.154690 + 0.946 * 0.5 = 7.523224.
// ExpOfMinus skips exp where it underflows: it must be exp(-x) bit for bit on both sides
// of its threshold, and a Jet's derivative must be exp's too.
TEST(Stribeck, ExpOfMinusIsExpOfMinusXBitForBit) {
  for (double x : {0.0, 1e-300, 0.5, 700.0, 744.0, 744.4, 744.5, 745.0, 745.1, 745.13, 745.2,
                   745.9, 746.0, 746.0000001, 747.0, 1e4, 1e300,
                   std::numeric_limits<double>::infinity()}) {
    const double expected = std::exp(-x);
    const double got = ExpOfMinus(x);
    EXPECT_EQ(std::memcmp(&expected, &got, sizeof got), 0) << "x = " << x << ": " << got;
  }
  EXPECT_TRUE(std::isnan(ExpOfMinus(std::numeric_limits<double>::quiet_NaN())));
  for (double x : {3.0, 745.0, 746.5, 800.0}) {
    using Jet = ceres::Jet<double, 2>;
    Jet jet(x, 0);
    jet.v[1] = 2.0;
    const Jet got = ExpOfMinus(jet);
    const Jet expected = ceres::exp(-jet);
    EXPECT_EQ(got.a, expected.a) << x;
    EXPECT_EQ(got.v[0], expected.v[0]) << x;  // d/dx exp(-x) = -exp(-x), zero beyond 746
    EXPECT_EQ(got.v[1], expected.v[1]) << x;
  }
}

TEST(Stribeck, MatchesHandComputedValuesOnBothBranches) {
  EXPECT_NEAR(Torque(kTable2, 0.5), 7.523224434660001, 1e-12);
  EXPECT_NEAR(Torque(kTable2, -0.5), -6.263823124596881, 1e-12);
  EXPECT_NEAR(Torque(kTable2, -3.0), -5.726705968283053, 1e-12);
  // Far from zero the Stribeck term has vanished: Fc + sigma v exactly.
  EXPECT_NEAR(Torque(kTable2, 2.0), 7.2401 + 0.946 * 2.0, 1e-12);
}

TEST(Stribeck, TendsToTheStaticTorqueNearZeroSpeed) {
  EXPECT_NEAR(Torque(kTable2, 1e-9), 6.0127, 1e-8);
  EXPECT_NEAR(Torque(kTable2, -1e-9), -6.2149, 1e-8);
  EXPECT_EQ(Torque(kTable2, 0.0), 0.0);
}

TEST(Stribeck, OpposesMotionOnBothBranches) {
  for (double v = 0.01; v < 10.0; v *= 1.5) {
    EXPECT_GT(Torque(kTable2, v), 0.0) << v;
    EXPECT_LT(Torque(kTable2, -v), 0.0) << v;
  }
}

TEST(Stribeck, BranchesAreIndependent) {
  StribeckParameters changed = kTable2;
  changed[StribeckParameters::kFcNeg] = 100.0;
  EXPECT_EQ(Torque(changed, 0.7), Torque(kTable2, 0.7));
  EXPECT_NE(Torque(changed, -0.7), Torque(kTable2, -0.7));
}

TEST(Stribeck, NamesUnitsAndScalesFollowEquation27) {
  const ParameterLayout layout = FrictionModel().Layout(DataScale{});
  ASSERT_EQ(layout.size(), StribeckParameters::kSize);
  EXPECT_EQ(layout[0].name, "Fc_pos");
  EXPECT_EQ(layout[7].name, "sigma_neg");
  EXPECT_EQ(layout[3].unit, "N*m*s/rad");
  EXPECT_EQ(layout.IndexOf("vs_neg"), StribeckParameters::kVsNeg);
  EXPECT_EQ(layout[StribeckParameters::kVsPos].scale, SearchScale::kLog);
  // The speeds alone on the log scale, as a minimiser is handed them.
  EXPECT_EQ(layout.LogScaled(),
            (std::vector<bool>{false, false, true, false, false, false, true, false}));
  EXPECT_FALSE(layout[StribeckParameters::kVsPos].linear);
  EXPECT_TRUE(layout[StribeckParameters::kFsNeg].linear);
  EXPECT_EQ(layout[StribeckParameters::kFsNeg].group, ParameterGroup::kNegative);
  EXPECT_THROW(layout.IndexOf("Fc"), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
