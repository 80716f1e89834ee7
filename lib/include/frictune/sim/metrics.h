#pragma once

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
  double steady_rms_error = 0.0; // RMS of e over t >= steady_start [rad]
  double max_abs_current = 0.0;  // [A]
  double chattering = 0.0;       // total variation of the current per second [A/s]
  double final_uncertainty_estimate = 0.0;  // U-hat at the end [rad/s^2]
};

// Throws std::invalid_argument for an empty trajectory or bad settings.
Metrics ComputeMetrics(const Trajectory& trajectory, const MetricsSettings& settings);

}  // namespace frictune
