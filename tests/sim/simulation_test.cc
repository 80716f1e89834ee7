#include "frictune/sim/simulation.h"

#include <gtest/gtest.h>

#include <vector>

#include "frictune/sim/config.h"

namespace frictune {
namespace {

// A run of 25 s at 1 ms has 25,001 samples, t = k ms: progress hears of samples 10,000
// and 20,000, at t = 9.999 and 19.999 s, and the run is the one made without it.
TEST(Simulation, ProgressHearsOfEveryTenThousandthSample) {
  SimulationConfig config;
  config.scenario.duration = 25.0;
  std::vector<double> heard;
  const SimulationResult watched = Simulate(config, [&heard](double time) { heard.push_back(time); });
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_NEAR(heard[0], 9.999, 1e-12);
  EXPECT_NEAR(heard[1], 19.999, 1e-12);
  const SimulationResult plain = Simulate(config);
  ASSERT_EQ(watched.trajectory.size(), 25001u);
  EXPECT_EQ(watched.trajectory.back().angle, plain.trajectory.back().angle);
  EXPECT_EQ(watched.metrics.iae, plain.metrics.iae);
}

}  // namespace
}  // namespace frictune
