#include "frictune/identify/comparison.h"

#include <gtest/gtest.h>

#include "test_problems.h"

namespace frictune {
namespace {

// On the measured sweeps nothing beats the exact solver, the best one is marked, and every
// excess is measured from it. (On drive 2 the local methods and a GA stop a few per cent
// above it, in another basin.)
TEST(CompareMethods, OnMeasuredDrivesNoMethodBeatsTheExactSolver) {
  PipelineOptions options;
  options.ga.generations = 500;
  options.ga.threads = 1;
  const std::vector<std::string> methods = {"ga", "ga+ceres", "ceres", "nlopt:LN_BOBYQA",
                                            "separable"};
  for (const char* drive : {"drive1", "drive2", "drive3"}) {
    const Measurements data = ReadMeasurementsCsv(
        testing::SourcePath(std::string("data/measured/rvimlab_tro2021_") + drive +
                            "_steady_state.csv"),
        Drive{}, nullptr);
    const MethodComparison comparison =
        CompareMethods(data, FrictionModel(), ScaleOf(data), DefaultBounds(FrictionModel(), ScaleOf(data)), methods, options);
    ASSERT_EQ(comparison.fits.size(), methods.size());
    const Fit& separable = comparison.fits[4];
    for (std::size_t i = 0; i < methods.size(); ++i) {
      EXPECT_EQ(comparison.fits[i].method, methods[i]);
      EXPECT_GE(comparison.fits[i].cost, separable.cost * (1.0 - 1e-9)) << drive << " " << methods[i];
      EXPECT_GE(comparison.ExcessOverBest(i), 0.0);
    }
    EXPECT_EQ(comparison.ExcessOverBest(comparison.best), 0.0);
    EXPECT_LE(comparison.ExcessOverBest(4), 1e-9) << drive;
  }
}

TEST(CompareMethods, ParsesAMethodListAndRejectsAnEmptyEntry) {
  EXPECT_EQ(ParseMethodList("ga,separable"), (std::vector<std::string>{"ga", "separable"}));
  EXPECT_THROW(ParseMethodList("ga,,separable"), std::invalid_argument);
  EXPECT_EQ(DefaultComparisonMethods().size(), 5u);
}

TEST(CompareMethods, ChecksEveryMethodBeforeRunningAny) {
  const Measurements data = testing::Table2Sweep();
  EXPECT_THROW(CompareMethods(data, FrictionModel(), ScaleOf(data), DefaultBounds(FrictionModel(), ScaleOf(data)), {"separable", "nlopt:NOPE"}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace frictune
