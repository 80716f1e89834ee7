#pragma once

#include <cstddef>
#include <optional>

#include "frictune/sim/trajectory.h"

namespace frictune {

struct MetricsSettings {
  double tolerance = 0.002;  // |e| band for the convergence time [rad], > 0 (2% of the
                             // paper's 0.1 rad amplitude)
  double steady_start = 5.0; // the steady RMS error is taken over t >= this [s], >= 0
};

// Figures of merit of one run, from the samples of the trajectory (integrals by the
// trapezoidal rule).
struct Metrics {
  // First time after which |e| stays within the tolerance to the end; empty when the last
  // sample is still outside.
  std::optional<double> convergence_time;  // [s]
  double iae = 0.0;              // integral of |e| [rad*s]
  double ise = 0.0;              // integral of e^2 [rad^2*s]
  double itae = 0.0;             // integral of t |e| [rad*s^2]
  // RMS of e over t >= steady_start; empty when the run ends before steady_start.
  std::optional<double> steady_rms_error;  // [rad]
  double max_abs_current = 0.0;  // [A]
  double chattering = 0.0;       // total variation of the current per second [A/s]
  double final_uncertainty_estimate = 0.0;  // U-hat at the end [rad/s^2]
};

// Metrics built sample by sample, so that a run need not keep its trajectory (the gain
// tuner runs thousands). Adding the samples of a trajectory in order gives exactly what
// ComputeMetrics gives for it.
class MetricsAccumulator {
 public:
  // Throws std::invalid_argument naming a bad setting.
  explicit MetricsAccumulator(const MetricsSettings& settings);

  void Add(const TrajectorySample& sample);
  std::size_t Samples() const { return samples_; }
  // Throws std::invalid_argument when fewer than two samples were added.
  Metrics Result() const;

 private:
  MetricsSettings settings_;
  Metrics metrics_;
  std::size_t samples_ = 0;
  TrajectorySample previous_;
  double start_time_ = 0.0;
  bool inside_ = false;       // |e| within the tolerance since inside_since_
  double inside_since_ = 0.0;
  double steady_sum_ = 0.0, steady_time_ = 0.0, variation_ = 0.0;
};

// Throws std::invalid_argument for an empty trajectory or bad settings.
Metrics ComputeMetrics(const Trajectory& trajectory, const MetricsSettings& settings);

}  // namespace frictune
