#pragma once

#include <memory>

#include <Eigen/Core>

#include "frictune/data/measurements.h"

namespace frictune {

// Derivatives of the identification objective by automatic differentiation (Ceres jets
// through the templated StribeckTorque of eq. (25)); never by finite differences.
class StribeckDerivatives {
 public:
  explicit StribeckDerivatives(const Measurements& data);
  ~StribeckDerivatives();
  StribeckDerivatives(const StribeckDerivatives&) = delete;
  StribeckDerivatives& operator=(const StribeckDerivatives&) = delete;

  // J_e of eq. (29) at x (eight values, eq. (27) order); fills dJ_e/dx (eight values).
  double CostAndGradient(const double* x, double* gradient) const;
  // d e_I / d x of eq. (28), one row per measurement (N x 8), from the very residual
  // blocks the Ceres identifier minimises.
  Eigen::MatrixXd ResidualJacobian(const double* x) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace frictune
