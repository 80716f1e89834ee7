#include "frictune/identify/identifier.h"

#include <gtest/gtest.h>

#include "frictune/data/csv_reader.h"
#include "test_problems.h"

namespace frictune {
namespace {

Measurements Rows(std::vector<double> speeds) {
  Measurements data;
  data.source = "sweep.csv";
  data.speed = speeds;
  for (double v : speeds) data.torque.push_back(v > 0 ? 1.0 : -1.0);
  return data;
}

TEST(CheckIdentifiable, BothBranchesWithEnoughRows) {
  std::vector<std::string> warnings;
  const BranchCoverage coverage = CheckIdentifiable(Rows({-4, -3, -2, -1, 1, 2, 3, 4}), &warnings);
  EXPECT_TRUE(coverage.positive);
  EXPECT_TRUE(coverage.negative);
  EXPECT_TRUE(warnings.empty());
}

TEST(CheckIdentifiable, ABranchWithoutRowsIsReportedUnidentifiable) {
  std::vector<std::string> warnings;
  const BranchCoverage coverage = CheckIdentifiable(Rows({1, 2, 3, 4, 5}), &warnings);
  EXPECT_TRUE(coverage.positive);
  EXPECT_FALSE(coverage.negative);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "sweep.csv: no rows with negative speed, so Fc_neg, Fs_neg, vs_neg, sigma_neg are "
            "unidentifiable and not reported");
}

TEST(CheckIdentifiable, TooFewRowsForABranchIsAnError) {
  try {
    CheckIdentifiable(Rows({-1, -2, -2, -1, 1, 2, 3, 4}), nullptr);
    FAIL() << "no error";
  } catch (const DataError& error) {
    EXPECT_EQ(std::string(error.what()),
              "sweep.csv: only 2 distinct negative speed(s), too few for the 4 parameters "
              "Fc_neg, Fs_neg, vs_neg, sigma_neg (at least 4 are needed)");
  }
}

TEST(ScoredFit, MarksTheParametersOfAMissingBranchUnidentified) {
  const Measurements data = Rows({1, 2, 3, 4});
  testing::OwnedProblem problem(data);
  const Fit fit = ScoredFit(*problem, "test", testing::Table2Vector());
  EXPECT_TRUE(fit.identified[StribeckParameters::kSigmaPos]);
  EXPECT_FALSE(fit.identified[StribeckParameters::kFcNeg]);
  EXPECT_EQ(fit.samples, 4u);
  EXPECT_GT(fit.cost, 0.0);
  EXPECT_EQ(fit.Param("vs_neg"), StribeckParameters::PaperTable2()[StribeckParameters::kVsNeg]);
}

}  // namespace
}  // namespace frictune
