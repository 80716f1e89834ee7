#include "frictune/sim/metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {

MetricsAccumulator::MetricsAccumulator(const MetricsSettings& settings) : settings_(settings) {
  RequireAbove("metrics.tolerance", settings.tolerance, 0.0);
  RequireAtLeast("metrics.steady_start", settings.steady_start, 0.0);
}

void MetricsAccumulator::Add(const TrajectorySample& b) {
  // The convergence time is the start of the last stretch of samples inside the band.
  if (std::abs(b.error) <= settings_.tolerance) {
    if (!inside_) inside_since_ = b.time;
    inside_ = true;
  } else {
    inside_ = false;
  }
  metrics_.max_abs_current = std::max(metrics_.max_abs_current, std::abs(b.current));
  if (samples_ == 0) {
    start_time_ = b.time;
  } else {
    const TrajectorySample& a = previous_;
    const double dt = b.time - a.time;
    metrics_.iae += 0.5 * dt * (std::abs(a.error) + std::abs(b.error));
    metrics_.ise += 0.5 * dt * (a.error * a.error + b.error * b.error);
    metrics_.itae += 0.5 * dt * (a.time * std::abs(a.error) + b.time * std::abs(b.error));
    if (a.time >= settings_.steady_start) {
      steady_sum_ += 0.5 * dt * (a.error * a.error + b.error * b.error);
      steady_time_ += dt;
    }
    variation_ += std::abs(b.current - a.current);
  }
  previous_ = b;
  ++samples_;
}

Metrics MetricsAccumulator::Result() const {
  if (samples_ < 2) throw std::invalid_argument("a trajectory needs two samples");
  Metrics metrics = metrics_;
  if (inside_) metrics.convergence_time = inside_since_;
  const double duration = previous_.time - start_time_;
  if (steady_time_ > 0.0) metrics.steady_rms_error = std::sqrt(steady_sum_ / steady_time_);
  metrics.chattering = duration > 0.0 ? variation_ / duration : 0.0;
  metrics.final_uncertainty_estimate = previous_.uncertainty_estimate;
  return metrics;
}

Metrics ComputeMetrics(const Trajectory& trajectory, const MetricsSettings& settings) {
  MetricsAccumulator accumulator(settings);
  for (const TrajectorySample& sample : trajectory) accumulator.Add(sample);
  return accumulator.Result();
}

}  // namespace frictune
