#include "frictune/identify/genetic_identifier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ios>
#include <vector>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/separable_identifier.h"
#include "test_problems.h"

namespace frictune {
namespace {

Fit IdentifyWithGa(const Measurements& data, std::uint64_t seed,
                   GeneticAlgorithm::Options options = {},
                   GeneticIdentifier::SearchScales scales =
                       GeneticIdentifier::SearchScales::kLayout) {
  options.seed = seed;
  testing::OwnedProblem problem(data);
  return GeneticIdentifier(options, scales).Identify(*problem);
}

// How many of seeds 1-10 end within 1e-6 (relative) of the optimum, which the separable
// solver finds exactly, and how many in its basin (within 1 %). Table 2 has a deceptive
// local minimum (J_e = 0.80 at Fc_pos = 0, vs_pos = 3.7) beside the global one
// (J_e = 0.01819).
struct Table2Successes {
  int optimum = 0;
  int basin = 0;
};
Table2Successes CountTable2Successes(const GeneticAlgorithm::Options& options,
                                     GeneticIdentifier::SearchScales scales) {
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  testing::OwnedProblem problem(data);
  const double optimum = SeparableIdentifier({}).Identify(*problem).cost;
  Table2Successes successes;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Fit fit = IdentifyWithGa(data, seed, options, scales);
    EXPECT_LE(fit.evaluations, 3000000);  // M T at most: unchanged children are not re-evaluated
    EXPECT_GE(fit.cost, optimum * (1.0 - 1e-9));
    successes.optimum += fit.cost <= optimum * (1.0 + 1e-6);
    successes.basin += fit.cost <= optimum * 1.01;
  }
  return successes;
}

TEST(GeneticIdentifier, ReachesTheTable2OptimumForAtLeastNineOfTenSeeds) {
  if (testing::kSanitized) GTEST_SKIP() << "full-length GA runs are checked in the optimised build";
  const Table2Successes successes =
      CountTable2Successes({}, GeneticIdentifier::SearchScales::kLayout);
  EXPECT_GE(successes.optimum, 9);
}

// The paper's GA as section 3.3 gives it (one population, linear genes, uniform mutation
// steps) is measured, not passed: over seeds 1-10 it ends within 1 % of the optimum in
// none of 10 runs (one reaches the global basin without converging into it, nine stay
// in the deceptive local minimum; docs/method.md has 50 seeds: 1 of 50 within 1 %). The
// checks below are those figures, so a change in its operators shows here.
TEST(GeneticIdentifier, ThePapersGaReachesTheTable2BasinLessOften) {
  if (testing::kSanitized) GTEST_SKIP() << "full-length GA runs are checked in the optimised build";
  const Table2Successes successes = CountTable2Successes(
      GeneticAlgorithm::Paper(), GeneticIdentifier::SearchScales::kLinear);
  RecordProperty("table2_basin_of_10", successes.basin);
  RecordProperty("table2_optimum_of_10", successes.optimum);
  EXPECT_EQ(successes.basin, 0);
  EXPECT_EQ(successes.optimum, 0);
}

// The GA's random stream and its arithmetic on J_e are part of its contract: the
// identification results in docs/ come from them. These are the exact results of seed 1
// on the Table 2 sweep, frictune's GA and the paper's, as recorded; a change to the
// search (a draw added, moved or reordered, J_e summed in another order) fails here,
// one that only makes it faster passes. The bits depend on the instruction set (FMA
// contraction and Eigen's packet width under -march=native) and the optimiser, so the
// check runs where they were recorded: the optimised x86-64 build with AVX-512.
#if defined(__x86_64__) && defined(__AVX512F__) && !defined(FRICTUNE_SANITIZED)
constexpr bool kRecordedBuild = true;
#else
constexpr bool kRecordedBuild = false;
#endif

void ExpectRecordedFit(const Fit& fit, double cost, const std::vector<double>& params,
                       std::int64_t evaluations, double history_sum) {
  double sum = 0.0;
  for (double c : fit.cost_history) sum += c;
  EXPECT_EQ(fit.cost, cost) << std::hexfloat << fit.cost;
  ASSERT_EQ(fit.params.size(), params.size());
  for (std::size_t j = 0; j < params.size(); ++j) {
    EXPECT_EQ(fit.params[j], params[j]) << fit.layout[j].name << " = " << std::hexfloat
                                        << fit.params[j];
  }
  EXPECT_EQ(fit.evaluations, evaluations);
  EXPECT_EQ(sum, history_sum) << std::hexfloat << sum;
}

TEST(GeneticIdentifier, SeedOneGivesTheRecordedTable2Fits) {
  if (!kRecordedBuild) GTEST_SKIP() << "the recorded bits are those of the optimised AVX-512 build";
  const Measurements data = ReadMeasurementsCsv(testing::Table2SweepPath(), Drive{}, nullptr);
  ExpectRecordedFit(IdentifyWithGa(data, 1), 0x1.29fc6f9e5c8e8p-6,
                    {0x1.ceb08e40aa7ecp+2, 0x1.817c05c75fa5dp+2, 0x1.7aee63b03dad9p-2,
                     0x1.e792dec83175p-1, 0x1.0df97fe609a2ap-2, 0x1.8dcc05c81795bp+2,
                     0x1.45e046145b1cfp+0, 0x1.cf12419e2412p+0},
                    2095486, 0x1.46034d5cd786ep+10);
  ExpectRecordedFit(IdentifyWithGa(data, 1, GeneticAlgorithm::Paper(),
                                   GeneticIdentifier::SearchScales::kLinear),
                    0x1.ab856440aef9fp-1,
                    {0x1.b9ddee4183a59p-9, 0x1.8a4b90ac6d1ap+2, 0x1.e353300d9ca55p+1,
                     0x1.20b3e8b7e4f0ap+1, 0x1.326c6a0739257p-1, 0x1.8ef899c3a26bdp+2,
                     0x1.3c3b07e7ea367p+0, 0x1.b7bba086ecc58p+0},
                    808699, 0x1.3c009579cddd2p+13);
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
