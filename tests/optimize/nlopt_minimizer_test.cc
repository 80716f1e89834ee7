#include "frictune/optimize/nlopt_minimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace frictune {
namespace {

// Rosenbrock's valley in [-2, 2]^2, minimum 0 at (1, 1), with its gradient.
BoxProblem Rosenbrock() {
  BoxProblem problem;
  problem.lower = {-2, -2};
  problem.upper = {2, 2};
  problem.cost = [](const double* x) {
    return 100.0 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1.0 - x[0], 2);
  };
  return problem;
}

double RosenbrockWithGradient(const double* x, double* g) {
  const double r = x[1] - x[0] * x[0];
  g[0] = -400.0 * r * x[0] - 2.0 * (1.0 - x[0]);
  g[1] = 200.0 * r;
  return 100.0 * r * r + std::pow(1.0 - x[0], 2);
}

NloptMinimizer::Options With(const std::string& algorithm) {
  NloptMinimizer::Options options;
  options.algorithm = algorithm;
  return options;
}

TEST(NloptMinimizer, LocalAlgorithmsWithAndWithoutGradientFindTheValleyFloor) {
  for (const char* algorithm : {"LN_BOBYQA", "LD_LBFGS"}) {
    const NloptMinimizer::Result result =
        NloptMinimizer(With(algorithm)).Minimize(Rosenbrock(), {-1.2, 1.0}, RosenbrockWithGradient);
    EXPECT_NEAR(result.x[0], 1.0, 1e-4) << algorithm;
    EXPECT_NEAR(result.x[1], 1.0, 1e-4) << algorithm;
    EXPECT_LT(result.cost, 1e-8) << algorithm;
    EXPECT_FALSE(result.failed) << algorithm;
    EXPECT_EQ(result.best_cost_history.size(), static_cast<std::size_t>(result.evaluations));
  }
}

// A valley along x1 = ln x0 over x0 in [1e-2, 1e2], minimum 0 at (e, 1), with its
// gradient in x.
double LogValley(const double* x, double* g) {
  const double r = x[1] - std::log(x[0]);
  if (g) {
    g[0] = -200.0 * r / x[0];
    g[1] = 200.0 * r - 2.0 * (1.0 - x[1]);
  }
  return 100.0 * r * r + std::pow(1.0 - x[1], 2);
}

TEST(NloptMinimizer, ALogScaleIsTheSameSearchAsTheCostDecodingItself) {
  // x0 on the log scale, against the same problem posed in z0 = ln x0 whose cost takes
  // the exp and whose gradient applies the chain rule: the same search, bit for bit,
  // with and without the gradient, and it finds the minimum.
  BoxProblem in_x;
  in_x.lower = {1e-2, -2.0};
  in_x.upper = {1e2, 2.0};
  in_x.log_scale = {true, false};
  in_x.cost = [](const double* x) { return LogValley(x, nullptr); };
  BoxProblem in_z;
  in_z.lower = {std::log(1e-2), -2.0};
  in_z.upper = {std::log(1e2), 2.0};
  in_z.cost = [](const double* z) {
    const double x[2] = {std::exp(z[0]), z[1]};
    return LogValley(x, nullptr);
  };
  const auto gradient_in_z = [](const double* z, double* g) {
    const double x[2] = {std::exp(z[0]), z[1]};
    const double cost = LogValley(x, g);
    g[0] *= x[0];
    return cost;
  };
  for (const char* algorithm : {"LN_BOBYQA", "LD_LBFGS", "GN_DIRECT_L"}) {
    NloptMinimizer::Options options = With(algorithm);
    options.max_evaluations = 3000;
    const NloptMinimizer minimizer(options);
    const NloptMinimizer::Result x = minimizer.Minimize(in_x, {50.0, -1.0}, LogValley);
    const NloptMinimizer::Result z =
        minimizer.Minimize(in_z, {std::log(50.0), -1.0}, gradient_in_z);
    EXPECT_EQ(x.x[0], std::exp(z.x[0])) << algorithm;
    EXPECT_EQ(x.x[1], z.x[1]) << algorithm;
    EXPECT_EQ(x.cost, z.cost) << algorithm;
    EXPECT_EQ(x.evaluations, z.evaluations) << algorithm;
    EXPECT_EQ(x.best_cost_history, z.best_cost_history) << algorithm;
    if (std::string(algorithm) != "GN_DIRECT_L") {
      EXPECT_NEAR(x.x[0], std::exp(1.0), 1e-3) << algorithm;
      EXPECT_NEAR(x.x[1], 1.0, 1e-4) << algorithm;
    }
  }
}

// A global search then a local polish: MLSL runs BOBYQA from its low-discrepancy starts
// and finds the lower of two wells, which a local run from the other well's side misses.
TEST(NloptMinimizer, MultistartWithALocalAlgorithmFindsTheGlobalWell) {
  BoxProblem problem;
  problem.lower = {-3};
  problem.upper = {3};
  // Wells at x = -2 (depth 1) and x = +2 (depth 2), separated by a hump at 0.
  problem.cost = [](const double* x) {
    return -std::exp(-std::pow(x[0] + 2.0, 2)) - 2.0 * std::exp(-std::pow(x[0] - 2.0, 2));
  };
  const NloptMinimizer::Result local = NloptMinimizer(With("LN_BOBYQA")).Minimize(problem, {-2.5});
  EXPECT_NEAR(local.x[0], -2.0, 1e-2);
  NloptMinimizer::Options options = With("G_MLSL_LDS");
  options.local_algorithm = "LN_BOBYQA";
  options.max_evaluations = 2000;
  const NloptMinimizer::Result global = NloptMinimizer(options).Minimize(problem, {-2.5});
  EXPECT_NEAR(global.x[0], 2.0, 1e-3) << global.termination << " " << global.evaluations;
  EXPECT_LE(global.evaluations, 2000);
  EXPECT_LT(global.cost, -1.99);  // a negative cost is minimised as any other
}

TEST(NloptMinimizer, StopsAtTheBudget) {
  NloptMinimizer::Options options = With("GN_DIRECT_L");
  options.max_evaluations = 50;
  const NloptMinimizer::Result result = NloptMinimizer(options).Minimize(Rosenbrock(), {0, 0});
  EXPECT_EQ(result.evaluations, 50);
  EXPECT_EQ(result.termination, "MAXEVAL_REACHED");
}

// DIRECT samples the box from its centre and never visits the start; started at the
// optimum, a few evaluations cannot reach it, yet the result is the start, evaluated first
// within the budget.
TEST(NloptMinimizer, AGlobalAlgorithmReturnsNothingWorseThanItsStart) {
  for (std::int64_t budget : {1, 5}) {
    NloptMinimizer::Options options = With("GN_DIRECT_L");
    options.max_evaluations = budget;
    const NloptMinimizer::Result result = NloptMinimizer(options).Minimize(Rosenbrock(), {1, 1});
    EXPECT_EQ(result.cost, 0.0) << budget;
    EXPECT_EQ(result.x, (std::vector<double>{1, 1})) << budget;
    EXPECT_EQ(result.evaluations, budget);
    EXPECT_EQ(result.best_cost_history.front(), 0.0);
  }
  EXPECT_TRUE(NloptMinimizer::IsGlobal("GN_DIRECT_L"));
  EXPECT_TRUE(NloptMinimizer::IsGlobal("G_MLSL_LDS"));
  EXPECT_FALSE(NloptMinimizer::IsGlobal("LN_BOBYQA"));
  EXPECT_FALSE(NloptMinimizer::IsGlobal("AUGLAG"));
  EXPECT_FALSE(NloptMinimizer::IsGlobal("GA"));
}

TEST(NloptMinimizer, RethrowsWhatTheCostThrows) {
  BoxProblem problem = Rosenbrock();
  int calls = 0;
  problem.cost = [&calls](const double*) -> double {
    if (++calls == 5) throw std::runtime_error("cost failed at call 5");
    return 1.0;
  };
  try {
    NloptMinimizer(With("LN_BOBYQA")).Minimize(problem, {0, 0});
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "cost failed at call 5");
  }
  EXPECT_EQ(calls, 5);  // stopped at once
}

TEST(NloptMinimizer, AGradientAlgorithmWithoutAGradientIsRejected) {
  EXPECT_THROW(NloptMinimizer(With("LD_LBFGS")).Minimize(Rosenbrock(), {0, 0}),
               std::invalid_argument);
}

TEST(NloptMinimizer, RejectsBadSettingsAndStarts) {
  EXPECT_THROW(NloptMinimizer(With("LN_BOBYQUA")), std::invalid_argument);
  NloptMinimizer::Options options;
  options.max_evaluations = 0;
  EXPECT_THROW(NloptMinimizer{options}, std::invalid_argument);
  EXPECT_THROW(NloptMinimizer(With("LN_BOBYQA")).Minimize(Rosenbrock(), {0}),
               std::invalid_argument);
  // A log scale over a box that reaches zero.
  BoxProblem logarithmic = Rosenbrock();
  logarithmic.log_scale = {true, false};
  EXPECT_THROW(NloptMinimizer(With("LN_BOBYQA")).Minimize(logarithmic, {0.5, 0.5}),
               std::invalid_argument);
  EXPECT_TRUE(NloptMinimizer::IsAlgorithm("GN_CRS2_LM"));
  EXPECT_FALSE(NloptMinimizer::IsAlgorithm("ga"));
}

}  // namespace
}  // namespace frictune
