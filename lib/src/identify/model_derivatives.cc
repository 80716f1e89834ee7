#include "frictune/identify/model_derivatives.h"

#include "model_residual.h"

namespace frictune {

struct ModelDerivatives::Impl {
  Impl(const FrictionModel& m, const ModelData& d)
      : model(m),
        data(d),
        residuals(internal::MakeLogResiduals(&model, &data, internal::NonFinite::kKeep)) {}
  FrictionModel model;
  ModelData data;
  std::unique_ptr<ceres::CostFunction> residuals;  // every row's e_I
};

ModelDerivatives::ModelDerivatives(const FrictionModel& model, const ModelData& data)
    : impl_(std::make_unique<Impl>(model, data)) {}

ModelDerivatives::~ModelDerivatives() = default;

namespace {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// e_I of every row and its Jacobian at p, in one pass of the jets.
void Evaluate(const ceres::CostFunction& residuals, const double* p, Eigen::VectorXd* values,
              RowMajorMatrix* jacobian) {
  double* jacobians[] = {jacobian->data()};
  residuals.Evaluate(&p, values->data(), jacobians);
}

}  // namespace

Eigen::MatrixXd ModelDerivatives::ResidualJacobian(const double* p) const {
  const auto rows = static_cast<Eigen::Index>(impl_->data.size());
  Eigen::VectorXd residuals(rows);
  RowMajorMatrix jacobian(rows, impl_->model.ParameterCount());
  Evaluate(*impl_->residuals, p, &residuals, &jacobian);
  return jacobian;
}

double ModelDerivatives::CostAndGradient(const double* p, double* gradient) const {
  const auto rows = static_cast<Eigen::Index>(impl_->data.size());
  const int columns = impl_->model.ParameterCount();
  Eigen::VectorXd residuals(rows);
  RowMajorMatrix jacobian(rows, columns);
  Evaluate(*impl_->residuals, p, &residuals, &jacobian);
  Eigen::Map<Eigen::VectorXd>(gradient, columns) = jacobian.transpose() * residuals;
  return 0.5 * residuals.squaredNorm();
}

}  // namespace frictune
