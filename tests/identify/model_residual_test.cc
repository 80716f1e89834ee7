#include "model_residual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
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

// A LuGre log at parameters where the positive branch has no Stribeck magnitude (Fc_pos =
// Fs_pos = 0): the bristles' rate sigma0 |v| / g is infinite and the residuals are not
// finite. The evaluation fails, as Ceres's own check would make it, but Ceres prints
// nothing; at the paper's values the same problem evaluates.
TEST(ModelResiduals, AnEvaluationThatIsNotFiniteFailsWithoutPrintingTheBlock) {
  const FrictionModel model{ParseEffectList("lugre")};
  Measurements log;
  for (int i = 0; i < 50; ++i) {
    log.speed.push_back(std::sin(0.2 * i + 0.1));
    log.torque.push_back(7.0 * log.speed.back());
    log.signals["time"].push_back(0.01 * i);
  }
  const ModelData data = PrepareModelData(log, model);
  std::vector<double> params = PaperTable2Model().params;
  params.push_back(1e4);  // sigma0
  params.push_back(1.0);  // sigma1
  const auto evaluate = [&](std::vector<double> p, std::string* printed) {
    ceres::Problem problem(internal::ModelProblemOptions());
    internal::AddModelResiduals(&model, &data, p.data(), nullptr, &problem);
    double cost = 0.0;
    std::vector<double> residuals;
    ceres::CRSMatrix jacobian;
    ::testing::internal::CaptureStderr();
    const bool ok = problem.Evaluate(ceres::Problem::EvaluateOptions(), &cost, &residuals, nullptr, &jacobian);
    *printed = ::testing::internal::GetCapturedStderr();
    return ok;
  };
  std::string printed;
  EXPECT_TRUE(evaluate(params, &printed));
  EXPECT_EQ(printed, "");
  params[0] = params[1] = 0.0;
  EXPECT_FALSE(evaluate(params, &printed));
  EXPECT_EQ(printed, "");
}

}  // namespace
}  // namespace frictune
