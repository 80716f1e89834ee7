#include "frictune/diagnose/binned_structure.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace frictune {
namespace {

TEST(BinResiduals, MeansCountsAndFStatisticMatchTheirDefinitions) {
  // Three values, two rows each: bins of equal value, one-way ANOVA by hand.
  const std::vector<double> values = {3, 1, 2, 1, 3, 2};
  const std::vector<double> residuals = {5, 0, 2, 2, 7, 4};
  const BinnedStructure s = BinResiduals(values, residuals, 3, false);
  ASSERT_EQ(s.bins.size(), 3u);
  EXPECT_DOUBLE_EQ(s.bins[0].mean, 1.0);  // value 1: 0, 2
  EXPECT_DOUBLE_EQ(s.bins[1].mean, 3.0);  // value 2: 2, 4
  EXPECT_DOUBLE_EQ(s.bins[2].mean, 6.0);  // value 3: 5, 7
  EXPECT_EQ(s.bins[2].count, 2);
  // grand mean 10/3; SSB = 2[(1-10/3)^2 + (3-10/3)^2 + (6-10/3)^2] = 76/3; SSW = 6.
  EXPECT_NEAR(s.f_statistic, (76.0 / 3.0 / 2.0) / (6.0 / 3.0), 1e-12);
  EXPECT_EQ(s.between_df, 2);
  EXPECT_EQ(s.within_df, 3);
  // F(2, 3) upper tail at 6.333: (1 + 2F/3)^(-3/2) for 2 numerator degrees of freedom.
  const double f = s.f_statistic;
  EXPECT_NEAR(s.p_value, std::pow(1.0 + 2.0 * f / 3.0, -1.5), 1e-10);
}

TEST(BinResiduals, RowsOfOneValueAreNeverSplit) {
  std::vector<double> values, residuals;
  for (int v = 0; v < 5; ++v) {
    for (int r = 0; r < 7; ++r) {
      values.push_back(v);
      residuals.push_back(r);
    }
  }
  const BinnedStructure s = BinResiduals(values, residuals, 4, false);
  for (const ResidualBin& bin : s.bins) EXPECT_EQ(bin.count % 7, 0) << bin.low << " " << bin.high;
}

TEST(BinResiduals, PureNoiseIsRejectedAtTheNominalRate) {
  // Under the null the p-value is uniform: 5 % of 400 draws below 0.05, binomial sd 1.1 %.
  std::mt19937_64 random(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> position(0.0, 10.0);
  int rejected = 0;
  for (int draw = 0; draw < 400; ++draw) {
    std::vector<double> values(300), residuals(300);
    for (int i = 0; i < 300; ++i) {
      values[i] = position(random);
      residuals[i] = noise(random);
    }
    rejected += BinResiduals(values, residuals, 12, false).p_value < 0.05;
  }
  EXPECT_GE(rejected, 8);
  EXPECT_LE(rejected, 34);
}

TEST(BinResiduals, FindsAStepAndItsRegion) {
  std::mt19937_64 random(9);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<double> values, residuals;
  for (int i = 0; i < 600; ++i) {
    const double v = 0.01 * std::pow(500.0, i / 599.0);  // log-spaced 0.01..5
    values.push_back(v);
    residuals.push_back((v < 0.08 ? 0.2 : 0.0) + noise(random));
  }
  const BinnedStructure s = BinResiduals(values, residuals, 12, true);
  EXPECT_LT(s.p_value, 1e-12);
  const BiasRegion region = LargestBias(s);
  EXPECT_NEAR(region.mean, 0.2, 0.03);
  EXPECT_NEAR(region.low, 0.01, 1e-9);
  EXPECT_GT(region.high, 0.06);
  EXPECT_LT(region.high, 0.1);
}

TEST(BinResiduals, RejectsBadInput) {
  EXPECT_THROW(BinResiduals({1, 2}, {1}, 4, false), std::invalid_argument);
  EXPECT_THROW(BinResiduals({1, 2}, {1, 2}, 1, false), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
