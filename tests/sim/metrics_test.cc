#include "frictune/sim/metrics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace frictune {
namespace {

// e(t) = 0.01 for t < 1 s, then 0; current alternating +-1 A every 0.5 s.
Trajectory Steps() {
  Trajectory trajectory;
  for (int i = 0; i <= 40; ++i) {
    TrajectorySample p;
    p.time = 0.1 * i;
    p.error = p.time < 1.0 - 1e-9 ? 0.01 : 0.0;
    p.current = (i / 5) % 2 ? 1.0 : -1.0;
    p.uncertainty_estimate = 0.5 * i;
    trajectory.push_back(p);
  }
  return trajectory;
}

TEST(Metrics, MatchHandComputedValues) {
  MetricsSettings settings;
  settings.tolerance = 0.005;
  settings.steady_start = 2.0;
  const Metrics m = ComputeMetrics(Steps(), settings);
  ASSERT_TRUE(m.convergence_time.has_value());
  EXPECT_NEAR(*m.convergence_time, 1.0, 1e-12);
  // Trapezoids: 0.01 over [0, 0.9] and a ramp to 0 over [0.9, 1.0].
  EXPECT_NEAR(m.iae, 0.01 * 0.9 + 0.5 * 0.01 * 0.1, 1e-12);
  EXPECT_NEAR(m.ise, 1e-4 * 0.9 + 0.5 * 1e-4 * 0.1, 1e-12);
  EXPECT_EQ(m.steady_rms_error, 0.0);
  // A run that ends before the steady window has no steady error, rather than zero.
  settings.steady_start = 5.0;
  EXPECT_FALSE(ComputeMetrics(Steps(), settings).steady_rms_error.has_value());
  EXPECT_EQ(m.max_abs_current, 1.0);
  // Eight 2 A reversals (at samples 5, 10, ..., 40) in 4 s.
  EXPECT_NEAR(m.chattering, 8 * 2.0 / 4.0, 1e-12);
  EXPECT_EQ(m.final_uncertainty_estimate, 20.0);
}

TEST(Metrics, ConvergenceIsEmptyWhenTheLastSampleIsOutside) {
  Trajectory trajectory = Steps();
  trajectory.back().error = 0.1;
  EXPECT_FALSE(ComputeMetrics(trajectory, MetricsSettings{}).convergence_time.has_value());
}

TEST(Metrics, ConvergenceIsTheStartOfTheLastStretchInside) {
  // Inside from 1.0 s, out again at 2.0 s, back in from 2.1 s: the first entry does not count.
  Trajectory trajectory = Steps();
  trajectory[20].error = 0.1;
  const Metrics m = ComputeMetrics(trajectory, MetricsSettings{});
  ASSERT_TRUE(m.convergence_time.has_value());
  EXPECT_NEAR(*m.convergence_time, 2.1, 1e-12);
}

TEST(Metrics, TheAccumulatorNeedsTwoSamples) {
  MetricsAccumulator accumulator{MetricsSettings{}};
  accumulator.Add(Steps().front());
  EXPECT_THROW(accumulator.Result(), std::invalid_argument);
}

TEST(Metrics, RejectsAZeroTolerance) {
  MetricsSettings settings;
  settings.tolerance = 0.0;
  EXPECT_THROW(ComputeMetrics(Steps(), settings), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
