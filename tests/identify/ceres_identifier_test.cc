#include "frictune/identify/ceres_identifier.h"

#include <gtest/gtest.h>

#include <random>

#include "frictune/identify/separable_identifier.h"
#include "test_problems.h"

namespace frictune {
namespace {

using testing::DefaultProblem;
using testing::RelativeDifference;

// The exact optimum of the sweep, from the separable solver (checked against brute force
// in its own test).
double SeparableCost(const IdentifyProblem& problem) {
  return SeparableIdentifier({}).Identify(problem).cost;
}

TEST(CeresIdentifier, FromTheDataDerivedGuessReachesTheExactOptimumWithin1e9) {
  const Measurements data = testing::Table2Sweep();
  const testing::OwnedProblem problem(data);
  const Fit fit = CeresIdentifier({}).Identify(problem);
  EXPECT_LT(RelativeDifference(fit.cost, SeparableCost(problem)), 1e-9);
}

TEST(CeresIdentifier, DoglegReachesTheSameOptimum) {
  const Measurements data = testing::Table2Sweep();
  const testing::OwnedProblem problem(data);
  CeresIdentifier::Options options;
  options.trust_region = CeresIdentifier::TrustRegion::kDogleg;
  EXPECT_LT(RelativeDifference(CeresIdentifier(options).Identify(problem).cost,
                               SeparableCost(problem)),
            1e-9);
}

TEST(CeresIdentifier, CarriesTheSolverSummaryInTheFit) {
  const Measurements data = testing::Table2Sweep();
  const Fit fit = CeresIdentifier({}).Identify(DefaultProblem(data));
  ASSERT_EQ(fit.stages.size(), 1u);
  const FitStage& stage = fit.stages[0];
  EXPECT_EQ(stage.method, "ceres");
  EXPECT_EQ(stage.termination, "CONVERGENCE");
  EXPECT_FALSE(stage.message.empty());
  EXPECT_GT(stage.iterations, 0);
  EXPECT_GT(stage.evaluations, stage.iterations);
  EXPECT_GT(stage.initial_cost, stage.final_cost);
  // Without a loss Ceres minimises 1/2 sum e^2, which is J_e itself.
  EXPECT_EQ(stage.objective, "J_e");
  EXPECT_NEAR(stage.final_cost, fit.cost, 1e-12 * fit.cost);
  EXPECT_EQ(fit.termination.rfind("CONVERGENCE: ", 0), 0u);
}

// 10 % of the rows get a gross error of 1 to 3 N*m (the noise is 0.001 N*m, so plain
// least squares' error comes from the outliers alone). A robust loss with a scale of
// 0.05 N*m discounts them; least squares is pulled off.
TEST(CeresIdentifier, RobustLossesResistTenPercentGrossOutliersWhereLeastSquaresDoesNot) {
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  Measurements data = testing::StribeckSweep(truth, "log:0.02:5:50", 0.001, 3);
  std::mt19937_64 rng(4);
  std::vector<std::size_t> rows(data.size());
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  std::shuffle(rows.begin(), rows.end(), rng);
  for (std::size_t k = 0; k < data.size() / 10; ++k) {
    const double size = std::uniform_real_distribution<double>(1.0, 3.0)(rng);
    data.torque[rows[k]] += k % 2 == 0 ? size : -size;
  }
  const testing::OwnedProblem problem(data);

  auto worst_error = [&truth](const Fit& fit) {
    double worst = 0.0;
    for (int i = 0; i < StribeckParameters::kSize; ++i) {
      worst = std::max(worst, RelativeDifference(fit.params[i], truth[i]));
    }
    return worst;
  };
  for (const auto loss : {CeresIdentifier::Loss::kHuber, CeresIdentifier::Loss::kCauchy}) {
    CeresIdentifier::Options options;
    options.loss = loss;
    options.loss_scale = 0.05;
    const Fit fit = CeresIdentifier(options).Identify(problem);
    EXPECT_LT(worst_error(fit), 0.03) << LossName(loss);
    EXPECT_EQ(fit.stages[0].objective, LossName(loss) + "(0.05)");
  }
  EXPECT_GT(worst_error(SeparableIdentifier({}).Identify(problem)), 0.03);
  EXPECT_GT(worst_error(CeresIdentifier({}).Identify(problem)), 0.03);
}

TEST(CeresIdentifier, LeavesABranchWithoutDataUnidentified) {
  const Measurements negative = testing::Branch(testing::Table2Sweep(), -1.0);
  const Fit fit = CeresIdentifier({}).Identify(DefaultProblem(negative));
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(fit.identified[i]);
  for (int i = 4; i < 8; ++i) EXPECT_TRUE(fit.identified[i]);
  EXPECT_LT(fit.rms, 0.03);
}

TEST(CeresIdentifier, RejectsASettingNamingItsValue) {
  CeresIdentifier::Options options;
  options.function_tolerance = -1.0;
  EXPECT_THROW(CeresIdentifier{options}, std::invalid_argument);
  EXPECT_THROW(ParseLoss("tukey"), std::invalid_argument);
  EXPECT_EQ(ParseTrustRegion("dogleg"), CeresIdentifier::TrustRegion::kDogleg);
}

}  // namespace
}  // namespace frictune
