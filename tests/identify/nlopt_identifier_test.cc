#include "frictune/identify/nlopt_identifier.h"

#include <gtest/gtest.h>

#include "frictune/identify/separable_identifier.h"
#include "test_problems.h"

namespace frictune {
namespace {

using testing::DefaultProblem;
using testing::RelativeDifference;

Fit RunNlopt(const std::string& algorithm, const IdentifyProblem& problem) {
  NloptIdentifier::Options options;
  options.algorithm = algorithm;
  return NloptIdentifier(options).Identify(problem);
}

// From the data-derived guess, a gradient-based (autodiff gradient) and a derivative-free
// local algorithm both converge to the exact optimum. Their stopping tests are relative
// (xtol 1e-10, ftol 1e-15), so J_e agrees to far better than 1e-7.
TEST(NloptIdentifier, GradientBasedAndDerivativeFreeAlgorithmsConvergeToTheOptimum) {
  const Measurements data = testing::Table2Sweep();
  const testing::OwnedProblem problem(data);
  const double optimum = SeparableIdentifier({}).Identify(problem).cost;
  for (const char* algorithm : {"LD_LBFGS", "LN_BOBYQA"}) {
    const Fit fit = RunNlopt(algorithm, problem);
    EXPECT_LT(RelativeDifference(fit.cost, optimum), 1e-7) << algorithm;
    EXPECT_EQ(fit.method, std::string("nlopt:") + algorithm);
    ASSERT_EQ(fit.stages.size(), 1u);
    EXPECT_GT(fit.stages[0].initial_cost, fit.cost) << algorithm;
    EXPECT_LT(fit.evaluations, 20000) << algorithm << " stopped on its tolerances";
  }
}

TEST(NloptIdentifier, MultistartRunsItsLocalAlgorithmWithinTheBudget) {
  const Measurements data = testing::Table2Sweep();
  NloptIdentifier::Options options;
  options.algorithm = "G_MLSL_LDS";
  options.local_algorithm = "LD_LBFGS";
  options.max_evaluations = 3000;
  const Fit fit = NloptIdentifier(options).Identify(DefaultProblem(data));
  EXPECT_LE(fit.evaluations, 3000);
  EXPECT_EQ(fit.stages[0].termination, "MAXEVAL_REACHED");
  EXPECT_LT(fit.cost, 0.8);  // below the deceptive local minimum
}

TEST(NloptIdentifier, RejectsAnUnknownAlgorithmNamingIt) {
  NloptIdentifier::Options options;
  options.algorithm = "LN_BOBYQUA";
  try {
    NloptIdentifier identifier(options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'LN_BOBYQUA'"), std::string::npos);
  }
  EXPECT_TRUE(IsNloptAlgorithm("GN_DIRECT_L"));
  EXPECT_FALSE(IsNloptAlgorithm("ga"));
}

}  // namespace
}  // namespace frictune
