// The paper's closed-loop claims, on the assumed plant of data/picking_manipulator.json.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"
#include "test_support.h"

namespace frictune {
namespace {

SimulationConfig Paper(double payload, const std::string& controller = "anftsm") {
  SimulationConfig config;
  config.plant.payload = payload;
  config.controller = controller;
  return config;
}

double ConvergenceOrInfinity(const Metrics& metrics) {
  return metrics.convergence_time.value_or(std::numeric_limits<double>::infinity());
}

// From 30 mrad off the reference the error must enter the 2 mrad band in finite time
// and never leave it again, on both of the paper's payloads.
TEST(ClosedLoop, AnftsmConvergesInFiniteTimeAndStaysOnBothPayloads) {
  for (double payload : {0.5, 1.5}) {
    SimulationConfig config = Paper(payload);
    config.scenario.initial_angle = 0.03;
    const SimulationResult result = Simulate(config);
    ASSERT_TRUE(result.metrics.convergence_time.has_value()) << payload;
    const double converged = *result.metrics.convergence_time;
    EXPECT_GT(converged, 0.1) << payload;
    EXPECT_LT(converged, 3.0) << payload;
    for (const TrajectorySample& p : result.trajectory) {
      if (p.time >= converged) {
        ASSERT_LE(std::abs(p.error), config.metrics.tolerance) << p.time;
      }
    }
  }
}

// Eq. (14) only ever adds; the dead zone and the projection keep the sum bounded over a
// run six times the paper's, under the sum of all disturbances.
TEST(ClosedLoop, UncertaintyEstimateIsNonDecreasingAndBounded) {
  SimulationConfig config = Paper(1.5);
  config.disturbance.kind = "sum";
  config.scenario.duration = 60.0;
  const SimulationResult result = Simulate(config);
  double previous = 0.0;
  for (const TrajectorySample& p : result.trajectory) {
    ASSERT_GE(p.uncertainty_estimate, previous) << p.time;
    ASSERT_LE(p.uncertainty_estimate, config.anftsm.estimate_limit) << p.time;
    previous = p.uncertainty_estimate;
  }
  EXPECT_GT(previous, 0.0);
}

// Without the projection doing the work: with the payload known, the state settles
// inside the dead zone and U-hat stops, far below the bound, for the rest of a 60 s run.
TEST(ClosedLoop, DeadZoneFreezesTheEstimateOnceTheErrorIsSmall) {
  SimulationConfig config = Paper(0.5);
  config.nominal_payload = 0.5;
  config.scenario.duration = 60.0;
  const SimulationResult result = Simulate(config);
  const double at_10s = result.trajectory[10000].uncertainty_estimate;
  EXPECT_GT(at_10s, 0.0);
  EXPECT_LT(at_10s, 0.8 * config.anftsm.estimate_limit);
  EXPECT_EQ(result.trajectory.back().uncertainty_estimate, at_10s);
}

// Figures 10-11: at 1.0 kg and the same 3 A limit, ANFTSM tracks better and sooner.
TEST(ClosedLoop, AnftsmBeatsConventionalSlidingModeAtOneKilogram) {
  const SimulationResult anftsm = Simulate(Paper(1.0, "anftsm"));
  const SimulationResult smc = Simulate(Paper(1.0, "smc"));
  EXPECT_LT(anftsm.metrics.iae, 0.5 * smc.metrics.iae);
  EXPECT_LT(ConvergenceOrInfinity(anftsm.metrics), ConvergenceOrInfinity(smc.metrics));
  EXPECT_LE(anftsm.metrics.max_abs_current, 3.0);
  EXPECT_LE(smc.metrics.max_abs_current, 3.0);
}

TEST(ClosedLoop, SaturationChattersLessThanSign) {
  SimulationConfig sat = Paper(1.0);
  SimulationConfig sgn = sat;
  sgn.anftsm.switching.kind = SwitchingFunction::Kind::kSign;
  const double with_sat = Simulate(sat).metrics.chattering;
  const double with_sgn = Simulate(sgn).metrics.chattering;
  EXPECT_LT(10.0 * with_sat, with_sgn) << with_sat << " vs " << with_sgn;
}

// The plant has Table 2's friction; the controller compensates with the model the GA
// identified from a noisy sweep of it (data/fits/table2_n100_ga.json), or not at all.
// The controller is told the true payload here, so friction is the uncertainty at stake.
TEST(ClosedLoop, CompensationWithTheIdentifiedModelLowersTheSteadyError) {
  SimulationConfig identified = Paper(1.0);
  identified.nominal_payload = 1.0;
  identified.friction_compensation = testing::SourcePath("data/fits/table2_n100_ga.json");
  SimulationConfig none = identified;
  none.friction_compensation = "off";
  const double with = Simulate(identified).metrics.steady_rms_error.value();
  const double without = Simulate(none).metrics.steady_rms_error.value();
  EXPECT_LT(with, 0.5 * without) << with << " vs " << without;
}

}  // namespace
}  // namespace frictune
