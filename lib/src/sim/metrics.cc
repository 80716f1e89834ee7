#include "frictune/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {

Metrics ComputeMetrics(const Trajectory& trajectory, const MetricsSettings& settings) {
  RequireAbove("metrics.tolerance", settings.tolerance, 0.0);
  RequireAtLeast("metrics.steady_start", settings.steady_start, 0.0);
  if (trajectory.size() < 2) throw std::invalid_argument("a trajectory needs two samples");

  Metrics metrics;
  // Walk backwards: the convergence time is the sample after the last one outside.
  std::size_t settled = trajectory.size();
  while (settled > 0 && std::abs(trajectory[settled - 1].error) <= settings.tolerance) --settled;
  if (settled < trajectory.size()) metrics.convergence_time = trajectory[settled].time;

  double steady_sum = 0.0, steady_time = 0.0, variation = 0.0;
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    const TrajectorySample& a = trajectory[i - 1];
    const TrajectorySample& b = trajectory[i];
    const double dt = b.time - a.time;
    metrics.iae += 0.5 * dt * (std::abs(a.error) + std::abs(b.error));
    metrics.ise += 0.5 * dt * (a.error * a.error + b.error * b.error);
    metrics.itae += 0.5 * dt * (a.time * std::abs(a.error) + b.time * std::abs(b.error));
    if (a.time >= settings.steady_start) {
      steady_sum += 0.5 * dt * (a.error * a.error + b.error * b.error);
      steady_time += dt;
    }
    variation += std::abs(b.current - a.current);
  }
  for (const TrajectorySample& p : trajectory) {
    metrics.max_abs_current = std::max(metrics.max_abs_current, std::abs(p.current));
  }
  const double duration = trajectory.back().time - trajectory.front().time;
  metrics.steady_rms_error = steady_time > 0.0 ? std::sqrt(steady_sum / steady_time) : 0.0;
  metrics.chattering = duration > 0.0 ? variation / duration : 0.0;
  metrics.final_uncertainty_estimate = trajectory.back().uncertainty_estimate;
  return metrics;
}

}  // namespace frictune
