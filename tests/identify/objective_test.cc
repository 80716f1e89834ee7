#include "frictune/identify/objective.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "frictune/data/csv_reader.h"
#include "test_problems.h"

namespace frictune {
namespace {

// J_e summed directly from eq. (28)-(29), sample by sample.
double DirectCost(const Measurements& data, const double* x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double e = data.torque[i] - testing::BaseTorque(x, data.speed[i]);
    sum += e * e;
  }
  return 0.5 * sum;
}

ModelObjective BaseObjective(const Measurements& data) {
  const FrictionModel base;
  return ModelObjective(base, PrepareModelData(data, base));
}

TEST(ModelObjective, TheBaseModelsVectorisedCostEqualsTheDirectSumAtRandomPoints) {
  const Measurements data = testing::Table2Sweep();
  const ModelObjective objective = BaseObjective(data);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.01, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    double x[8];
    for (double& value : x) value = unit(rng);
    const double direct = DirectCost(data, x);
    EXPECT_NEAR(objective.Cost(x), direct, 1e-12 * direct);
    EXPECT_NEAR(objective.TemplateCost(x), direct, 1e-12 * direct);
    EXPECT_NEAR(objective.Rms(x), std::sqrt(2.0 * direct / 100.0), 1e-12 * direct);
  }
}

TEST(ModelObjective, TheCostIsTheSumOfItsBranchTermsBitForBit) {
  const ModelObjective objective = BaseObjective(testing::Table2Sweep());
  const std::vector<double> p = testing::Table2Vector();
  ASSERT_EQ(objective.Blocks(), 2);
  EXPECT_EQ(objective.Cost(p.data()), objective.BlockCost(0, p.data()) + objective.BlockCost(1, p.data()));
}

TEST(ModelObjective, TheTable2TruthHasItsPublishedCost) {
  // The file header gives J_e = 0.020945 at the true (Table 2) parameters.
  const ModelObjective objective = BaseObjective(testing::Table2Sweep());
  EXPECT_NEAR(objective.Cost(testing::Table2Vector().data()), 0.020945, 5e-7);
}

TEST(ModelObjective, ResidualsAreInMeasurementOrder) {
  Measurements data;
  data.speed = {1.0, -1.0, 2.0};
  data.torque = {10.0, -10.0, 11.0};
  const ModelObjective objective = BaseObjective(data);
  const std::vector<double> p = testing::Table2Vector();
  const Eigen::VectorXd r = objective.Residuals(p.data());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(r[i], data.torque[i] - testing::BaseTorque(p.data(), data.speed[i]));
  }
  EXPECT_NEAR(objective.Cost(p.data()), 0.5 * r.squaredNorm(), 1e-12);
}

TEST(ModelObjective, ABranchWithoutDataCostsNothing) {
  Measurements data;
  data.speed = {1.0, 2.0};
  data.torque = {8.0, 9.0};
  const ModelObjective objective = BaseObjective(data);
  EXPECT_TRUE(objective.HasPositive());
  EXPECT_FALSE(objective.HasNegative());
  std::vector<double> p = testing::Table2Vector();
  const double before = objective.Cost(p.data());
  p[StribeckParameters::kFcNeg] = 99.0;
  EXPECT_EQ(objective.Cost(p.data()), before);
}

TEST(ModelObjective, ASharedParameterJoinsTheBranchesIntoOneCostTerm) {
  Measurements data = testing::Table2Sweep();
  for (std::size_t i = 0; i < data.size(); ++i) data.signals["position"].push_back(0.01 * i);
  const FrictionModel ripple(ParseEffectList("position-ripple:harmonics=1"));
  const ModelObjective objective(ripple, PrepareModelData(data, ripple));
  EXPECT_EQ(objective.Blocks(), 1);
  std::vector<double> p = testing::Table2Vector();
  p.insert(p.end(), {0.3, 0.1, -0.05});  // period, a1, b1
  EXPECT_EQ(objective.BlockCost(0, p.data()), objective.Cost(p.data()));
  EXPECT_NEAR(objective.Cost(p.data()), objective.TemplateCost(p.data()), 1e-12 * objective.Cost(p.data()));
}

}  // namespace
}  // namespace frictune
