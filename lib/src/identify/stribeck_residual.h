#pragma once

// Ceres adapter of the Stribeck residual, private to the library: Ceres stays out of the
// public headers.

#include <ceres/ceres.h>

#include "frictune/data/measurements.h"
#include "frictune/friction/stribeck.h"

namespace frictune::internal {

// e_I of eq. (28) for one row, on the four parameters of the row's branch. The model is
// StribeckTorque itself: the branch block is placed into its half of an eq. (27) vector
// (the other half is never read for this row's speed), so Ceres differentiates exactly the
// function the GA and NLopt evaluate.
struct StribeckResidual {
  double speed;
  double torque;

  template <typename T>
  bool operator()(const T* const branch, T* residual) const {
    const int offset = speed > 0.0 ? 0 : 4;
    T x[StribeckParameters::kSize];
    for (int k = 0; k < 4; ++k) {
      x[offset + k] = branch[k];
      x[4 - offset + k] = T(1.0);
    }
    residual[0] = T(torque) - StribeckTorque(x, speed);
    return true;
  }

  static ceres::CostFunction* Create(double speed, double torque) {
    return new ceres::AutoDiffCostFunction<StribeckResidual, 1, 4>(
        new StribeckResidual{speed, torque});
  }
};

// One residual block per row on the block x (positive rows) or x + 4 (negative rows);
// `loss` (may be null) is shared, so the problem must not own it.
inline void AddStribeckResiduals(const Measurements& data, double* x, ceres::LossFunction* loss,
                                 ceres::Problem* problem) {
  for (std::size_t i = 0; i < data.size(); ++i) {
    double* block = data.speed[i] > 0.0 ? x : x + 4;
    problem->AddResidualBlock(StribeckResidual::Create(data.speed[i], data.torque[i]), loss,
                              block);
  }
}

// Problem options for problems built by AddStribeckResiduals: the caller keeps the loss.
inline ceres::Problem::Options StribeckProblemOptions() {
  ceres::Problem::Options options;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

}  // namespace frictune::internal
