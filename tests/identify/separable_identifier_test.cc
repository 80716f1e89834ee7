#include "frictune/identify/separable_identifier.h"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/model_derivatives.h"
#include "../diagnose/hidden_effect_data.h"
#include "test_problems.h"

namespace frictune {
namespace {

using testing::RelativeDifference;

// Brute force, sharing no code with the solver: a fine log grid of vs per branch and, at
// each, the unconstrained linear least squares by column-pivoting QR of the design
// matrix [1 - g, g, v], counted only where it lies inside the box (so the grid's best is
// an upper bound of the bounded optimum). Returns the best J_e of both branches and the
// best vs of each.
struct GridOptimum {
  double cost = 0.0;
  double vs[2] = {0.0, 0.0};
};
GridOptimum BruteForceGrid(const Measurements& data, const ParameterBounds& bounds, int points) {
  GridOptimum optimum;
  for (int branch = 0; branch < 2; ++branch) {
    const Measurements rows = testing::Branch(data, branch == 0 ? 1.0 : -1.0);
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
    Eigen::VectorXd v(n), t(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      v[i] = std::abs(rows.speed[i]);
      t[i] = rows.speed[i] > 0.0 ? rows.torque[i] : -rows.torque[i];
    }
    const double lo = std::log(bounds.lower[4 * branch + 2]);
    const double hi = std::log(bounds.upper[4 * branch + 2]);
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < points; ++k) {
      const double vs = std::exp(lo + (hi - lo) * k / (points - 1));
      Eigen::MatrixXd A(n, 3);
      for (Eigen::Index i = 0; i < n; ++i) {
        const double g = std::exp(-(v[i] / vs) * (v[i] / vs));
        A.row(i) << 1.0 - g, g, v[i];
      }
      const Eigen::Vector3d theta = A.colPivHouseholderQr().solve(t);
      const int o = 4 * branch;
      const double box[3][2] = {{bounds.lower[o], bounds.upper[o]},
                                {bounds.lower[o + 1], bounds.upper[o + 1]},
                                {bounds.lower[o + 3], bounds.upper[o + 3]}};
      bool inside = true;
      for (int j = 0; j < 3; ++j) inside = inside && theta[j] >= box[j][0] && theta[j] <= box[j][1];
      if (!inside) continue;
      const double cost = 0.5 * (A * theta - t).squaredNorm();
      if (cost < best) {
        best = cost;
        optimum.vs[branch] = vs;
      }
    }
    optimum.cost += best;
  }
  return optimum;
}

TEST(SeparableIdentifier, EqualsABruteForceGridSearchOnTheTable2Sweep) {
  const Measurements data = testing::Table2Sweep();
  testing::OwnedProblem problem(data);
  const Fit fit = SeparableIdentifier({}).Identify(*problem);
  // 20000 points over the vs box [0.002, 10]: a step of 0.043 % in vs, so the grid's best
  // J_e lies above the optimum by a second-order amount, far below 1e-6 relative.
  const GridOptimum grid = BruteForceGrid(data, problem->bounds, 20000);
  EXPECT_LE(fit.cost, grid.cost * (1.0 + 1e-12));
  EXPECT_LT(RelativeDifference(fit.cost, grid.cost), 1e-6);
  EXPECT_NEAR(fit.cost, 0.018188, 5e-7);  // the optimum recorded with the data
  EXPECT_LT(RelativeDifference(fit.params[StribeckParameters::kVsPos], grid.vs[0]), 5e-4);
  EXPECT_LT(RelativeDifference(fit.params[StribeckParameters::kVsNeg], grid.vs[1]), 5e-4);
  EXPECT_EQ(fit.stages.size(), 1u);
  EXPECT_EQ(fit.stages[0].termination, "EXACT");
}

// With bounds that cut off the unconstrained optimum the solver must solve the bounded
// linear problem exactly, not clip. Checked independently in two ways: the point meets the
// first-order (KKT) conditions of the bounded problem with the autodiff gradient (zero
// along free parameters, pointing out of the box at active bounds), and no bounded Ceres
// run from 40 random starts finds a lower J_e. (Ceres' projected steps stall several
// per cent above the optimum here: active bounds are where the exact solver pays off.)
TEST(SeparableIdentifier, HonoursActiveBoundsExactlyAndBeatsEveryMultistartCeresRun) {
  const Measurements data = testing::Table2Sweep();
  testing::OwnedProblem owned(data);
  IdentifyProblem problem = *owned;
  problem.bounds = DefaultBounds(FrictionModel(), ScaleOf(data), {"Fc_neg=0.5:1", "sigma_pos=0:0.9"});
  const Fit fit = SeparableIdentifier({}).Identify(problem);
  EXPECT_EQ(fit.params[StribeckParameters::kFcNeg], 0.5);
  EXPECT_EQ(fit.params[StribeckParameters::kSigmaPos], 0.9);

  double gradient[StribeckParameters::kSize];
  ModelDerivatives(FrictionModel(), owned.data()).CostAndGradient(fit.params.data(), gradient);
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    // J_e's first-order change for a relative change of 1 in the parameter.
    const double sensitivity = gradient[i] * fit.params[i];
    if (i == StribeckParameters::kFcNeg) {
      EXPECT_GT(gradient[i], 0.0);  // J_e would fall below the lower bound
    } else if (i == StribeckParameters::kSigmaPos) {
      EXPECT_LT(gradient[i], 0.0);  // J_e would fall above the upper bound
    } else {
      // Brent stops once u = log vs is bracketed to about sqrt(eps) relative, where J_e is
      // flat to rounding: the gradient left along u is O(sqrt(eps)) of J_e (1e-6 to 6e-6
      // measured here) while J_e itself is exact to ~1e-15. The linear parameters are
      // solved exactly (1e-11 measured).
      const bool speed = i == StribeckParameters::kVsPos || i == StribeckParameters::kVsNeg;
      EXPECT_LT(std::abs(sensitivity), (speed ? 1e-4 : 1e-9) * fit.cost)
          << fit.layout[i].name;
    }
  }
  IdentifyProblem from_optimum = problem;
  from_optimum.start = &fit.params;
  EXPECT_GE(CeresIdentifier({}).Identify(from_optimum).cost, fit.cost * (1.0 - 1e-12));

  const CeresIdentifier ceres({});
  std::mt19937_64 rng(5);
  for (int run = 0; run < 40; ++run) {
    std::vector<double> start(StribeckParameters::kSize);
    for (int i = 0; i < StribeckParameters::kSize; ++i) {
      start[i] = std::uniform_real_distribution<double>(problem.bounds.lower[i],
                                                        problem.bounds.upper[i])(rng);
    }
    IdentifyProblem from = problem;
    from.start = &start;
    EXPECT_GE(ceres.Identify(from).cost, fit.cost * (1.0 - 1e-12)) << "run " << run;
  }
}

// Base + position-ripple + quadratic-viscous on the 1,000-row sinusoid log of the
// diagnosis tests (cogging and drag hidden, noise 0.02 N*m, seed 9). The ripple period is
// shared, so the two branches are one problem of three non-linear parameters, whose grid
// (6 values to an axis) has its best cells in the basin of vs_pos = 1.32 rad/s, where
// BOBYQA from them stops (J_e 0.495). The line searches from the best cell find vs_pos =
// 0.373 (J_e 0.206), where Ceres from the true parameters ends too.
TEST(SeparableIdentifier, FindsTheBasinTheGridStraddlesWhenARipplePeriodCouplesTheBranches) {
  const ParameterizedModel truth = testing::Truth(
      {ParseEffect("position-ripple"), ParseEffect("quadratic-viscous")},
      {{"ripple_period", 0.4}, {"ripple_a1", 0.2}, {"ripple_b1", 0.1}, {"ripple_a2", 0.05}, {"ripple_b2", 0.05},
       {"cq_pos", 0.1}, {"cq_neg", 0.05}});
  const Measurements data = GenerateMeasurements(truth, testing::SinusoidLog(), 0.02, 9);
  testing::OwnedProblem owned(data, truth.model);
  const Fit fit = SeparableIdentifier({}).Identify(*owned);
  IdentifyProblem from_truth = *owned;
  from_truth.start = &truth.params;
  const Fit local = CeresIdentifier({}).Identify(from_truth);
  EXPECT_NEAR(local.cost, 0.206156, 1e-5);
  EXPECT_LE(fit.cost, local.cost * (1.0 + 1e-6));
  EXPECT_NEAR(fit.params[StribeckParameters::kVsPos], 0.373, 0.005);
}

TEST(SeparableIdentifier, LeavesABranchWithoutDataUnidentified) {
  const Measurements positive = testing::Branch(testing::Table2Sweep(), 1.0);
  testing::OwnedProblem problem(positive);
  const Fit fit = SeparableIdentifier({}).Identify(*problem);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(fit.identified[i]);
  for (int i = 4; i < 8; ++i) EXPECT_FALSE(fit.identified[i]);
  EXPECT_LT(fit.rms, 0.03);
}

TEST(SeparableIdentifier, RejectsASettingNamingItsValue) {
  SeparableIdentifier::Options options;
  options.scan_points = 2;
  try {
    SeparableIdentifier identifier(options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("scan_points must be >= 3, while a value of 2"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace frictune
