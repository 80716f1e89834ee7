#include "model_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "frictune/friction/model_json.h"
#include "test_problems.h"

namespace frictune {
namespace {

// The Table 2 sweep's 100 rows under base + quadratic-viscous (10 parameters, two passes
// of 8 jets), at the paper's values with a drag of 0.02 on either branch.
struct Table2Drag {
  FrictionModel model{ParseEffectList("quadratic-viscous")};
  ModelData data = PrepareModelData(testing::Table2Sweep(), model);
  std::vector<double> params;
  Table2Drag() {
    params = PaperTable2Model().params;
    params.push_back(0.02);
    params.push_back(0.02);
  }
};

struct Evaluated {
  double cost = 0.0;
  std::vector<double> residuals;
  ceres::CRSMatrix jacobian;
};

// The problem AddModelResiduals builds, evaluated without its loss.
Evaluated Evaluate(Table2Drag& problem, ceres::LossFunction* loss, int* blocks) {
  ceres::Problem ceres_problem(internal::ModelProblemOptions());
  internal::AddModelResiduals(&problem.model, &problem.data, problem.params.data(), loss,
                              &ceres_problem);
  *blocks = ceres_problem.NumResidualBlocks();
  ceres::Problem::EvaluateOptions options;
  options.apply_loss_function = false;
  Evaluated result;
  ceres_problem.Evaluate(options, &result.cost, &result.residuals, nullptr, &result.jacobian);
  return result;
}

// 100 rows make a block of 64 and one of 36 without a loss, and 100 blocks of one row
// under one; both give J_e of eq. (29) as the objective computes it (fast path against
// template: within 1e-12), the residuals in row order, and the same Jacobian bit for bit,
// since each row's derivatives are the same jets whichever block holds the row.
TEST(ModelResiduals, RowsGoToCeresInBlocksOf64WithoutALossAndOneByOneUnderOne) {
  Table2Drag problem;
  const ModelObjective objective(problem.model, problem.data);
  int blocks = 0;
  const Evaluated chunked = Evaluate(problem, nullptr, &blocks);
  EXPECT_EQ(blocks, 2);
  ceres::HuberLoss huber(0.05);
  int row_blocks = 0;
  const Evaluated by_row = Evaluate(problem, &huber, &row_blocks);
  EXPECT_EQ(row_blocks, 100);

  const double cost = objective.Cost(problem.params.data());
  EXPECT_NEAR(chunked.cost, cost, 1e-12 * cost);
  EXPECT_NEAR(by_row.cost, cost, 1e-12 * cost);
  const Eigen::VectorXd residuals = objective.Residuals(problem.params.data());
  ASSERT_EQ(chunked.residuals.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    EXPECT_NEAR(chunked.residuals[i], residuals[i], 1e-12) << i;
    EXPECT_EQ(chunked.residuals[i], by_row.residuals[i]) << i;
  }
  EXPECT_EQ(chunked.jacobian.num_rows, 100);
  EXPECT_EQ(chunked.jacobian.num_cols, 10);
  EXPECT_EQ(chunked.jacobian.rows, by_row.jacobian.rows);
  EXPECT_EQ(chunked.jacobian.cols, by_row.jacobian.cols);
  EXPECT_EQ(chunked.jacobian.values, by_row.jacobian.values);
}

}  // namespace
}  // namespace frictune
