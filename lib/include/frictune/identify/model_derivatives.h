#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// Derivatives of the identification objective by automatic differentiation (Ceres jets
// through the templated FrictionModel::Torque); never by finite differences.
class ModelDerivatives {
 public:
  ModelDerivatives(const FrictionModel& model, const ModelData& data);
  ~ModelDerivatives();
  ModelDerivatives(const ModelDerivatives&) = delete;
  ModelDerivatives& operator=(const ModelDerivatives&) = delete;

  // J_e of eq. (29) at p (the model's parameters); fills dJ_e/dp.
  double CostAndGradient(const double* p, double* gradient) const;
  // d e_I / d p of eq. (28), one row per measurement (N x P).
  Eigen::MatrixXd ResidualJacobian(const double* p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace frictune
