#include "frictune/identify/genetic_identifier.h"

#include <gtest/gtest.h>

#include <cmath>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/objective.h"
#include "test_problems.h"

namespace frictune {
namespace {

Fit IdentifyWithGa(const Measurements& data, std::uint64_t seed) {
  GeneticAlgorithm::Options options;  // the paper's M = 300, T = 10000
  options.seed = seed;
  testing::OwnedProblem problem(data);
  return GeneticIdentifier(options).Identify(*problem);
}

// Table 2 has a deceptive local minimum (J_e = 0.80 at Fc_pos = 0, vs_pos = 3.7) beside
// the global one (J_e = 0.01819); the truth itself costs 0.020945 on this noisy sweep.
TEST(GeneticIdentifier, ReachesTheTable2OptimumForAtLeastNineOfTenSeeds) {
  if (testing::kSanitized) GTEST_SKIP() << "full-length GA runs are checked in the optimised build";
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  testing::OwnedProblem problem(data);
  const double truth_cost =
      ModelObjective(FrictionModel(), problem.data()).Cost(testing::Table2Vector().data());
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Fit fit = IdentifyWithGa(data, seed);
    EXPECT_LE(fit.evaluations, 3000000);  // M T at most: unchanged children are not re-evaluated
    if (fit.cost <= 1.01 * truth_cost) ++successes;
  }
  EXPECT_GE(successes, 9);
}

TEST(GeneticIdentifier, RecoversEveryParameterWithinTwoPercentWithoutNoise) {
  if (testing::kSanitized) GTEST_SKIP() << "full-length GA runs are checked in the optimised build";
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  const Measurements data = testing::StribeckSweep(truth, "log:0.02:5:50", 0.0, 1);
  const Fit fit = IdentifyWithGa(data, 1);
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    EXPECT_NEAR(fit.params[i], truth[i], 0.02 * std::abs(truth[i]))
        << fit.layout[i].name;
  }
}

TEST(GeneticIdentifier, FitsTheMeasuredDrive1SweepWithin3PercentRms) {
  if (testing::kSanitized) GTEST_SKIP() << "full-length GA runs are checked in the optimised build";
  const Measurements data = ReadMeasurementsCsv(
      testing::SourcePath("data/measured/rvimlab_tro2021_drive1_steady_state.csv"), Drive{},
      nullptr);
  double mean_abs_torque = 0.0;
  for (double t : data.torque) mean_abs_torque += std::abs(t) / data.size();
  const Fit fit = IdentifyWithGa(data, 1);
  EXPECT_LT(fit.rms, 0.03 * mean_abs_torque);
}

TEST(GeneticIdentifier, LeavesABranchWithoutDataUnidentified) {
  const Measurements all =
      testing::StribeckSweep(StribeckParameters::PaperTable2(), "log:0.02:5:20", 0.0, 1);
  Measurements positive;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all.speed[i] > 0) {
      positive.speed.push_back(all.speed[i]);
      positive.torque.push_back(all.torque[i]);
    }
  }
  GeneticAlgorithm::Options options;
  options.generations = 2000;
  testing::OwnedProblem problem(positive);
  const Fit fit = GeneticIdentifier(options).Identify(*problem);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(fit.identified[i]);
  for (int i = 4; i < 8; ++i) EXPECT_FALSE(fit.identified[i]);
  EXPECT_LT(fit.rms, 1e-3);
}

}  // namespace
}  // namespace frictune
