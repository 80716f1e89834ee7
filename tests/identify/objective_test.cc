#include "frictune/identify/objective.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "frictune/data/csv_reader.h"
#include "test_support.h"

namespace frictune {
namespace {

// J_e summed directly from eq. (28)-(29), sample by sample.
double DirectCost(const Measurements& data, const double* x) {
  double sum = 0.0;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double e = data.torque[i] - StribeckTorque(x, data.speed[i]);
    sum += e * e;
  }
  return 0.5 * sum;
}

TEST(StribeckObjective, VectorisedCostEqualsTheDirectSumAtRandomPoints) {
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  const StribeckObjective objective(data);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.01, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    double x[8];
    for (double& value : x) value = unit(rng);
    const double direct = DirectCost(data, x);
    EXPECT_NEAR(objective.Cost(x), direct, 1e-12 * direct);
    EXPECT_NEAR(objective.Rms(x), std::sqrt(2.0 * direct / 100.0), 1e-12 * direct);
  }
}

TEST(StribeckObjective, LogSpeedCostIsTheSumOfItsBranchTermsBitForBit) {
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  const StribeckObjective objective(data);
  StribeckParameters p = StribeckParameters::PaperTable2();
  double z[8];
  std::copy(p.values.begin(), p.values.end(), z);
  z[2] = std::log(z[2]);
  z[6] = std::log(z[6]);
  const double sum = objective.BranchCostWithLogStribeckSpeed(0, z) +
                     objective.BranchCostWithLogStribeckSpeed(1, z);
  EXPECT_EQ(objective.CostWithLogStribeckSpeeds(z), sum);
  EXPECT_NEAR(sum, objective.Cost(p.data()), 1e-12 * sum);
}

TEST(StribeckObjective, TheTable2OptimumAndTruthHaveTheirPublishedCosts) {
  // The file header gives J_e = 0.020945 at the true (Table 2) parameters.
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  const StribeckObjective objective(data);
  EXPECT_NEAR(objective.Cost(StribeckParameters::PaperTable2().data()), 0.020945, 5e-7);
}

TEST(StribeckObjective, ResidualsAreInMeasurementOrder) {
  Measurements data;
  data.speed = {1.0, -1.0, 2.0};
  data.torque = {10.0, -10.0, 11.0};
  const StribeckObjective objective(data);
  const StribeckParameters p = StribeckParameters::PaperTable2();
  const Eigen::VectorXd r = objective.Residuals(p.data());
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(r[i], data.torque[i] - StribeckTorque(p.data(), data.speed[i]));
  }
  EXPECT_NEAR(objective.Cost(p.data()), 0.5 * r.squaredNorm(), 1e-12);
}

TEST(StribeckObjective, ABranchWithoutDataCostsNothing) {
  Measurements data;
  data.speed = {1.0, 2.0};
  data.torque = {8.0, 9.0};
  const StribeckObjective objective(data);
  EXPECT_TRUE(objective.HasPositive());
  EXPECT_FALSE(objective.HasNegative());
  StribeckParameters p = StribeckParameters::PaperTable2();
  const double before = objective.Cost(p.data());
  p[StribeckParameters::kFcNeg] = 99.0;
  EXPECT_EQ(objective.Cost(p.data()), before);
}

}  // namespace
}  // namespace frictune
