#include "frictune/identify/stribeck_derivatives.h"

#include <vector>

#include "frictune/friction/stribeck.h"
#include "stribeck_residual.h"

namespace frictune {
namespace {

// J_e of eq. (29) as one templated function of all eight parameters, for the gradient.
struct StribeckCost {
  const Measurements* data;

  template <typename T>
  bool operator()(const T* const x, T* cost) const {
    T sum(0.0);
    for (std::size_t i = 0; i < data->size(); ++i) {
      const T e = T(data->torque[i]) - StribeckTorque(x, data->speed[i]);
      sum += e * e;
    }
    *cost = 0.5 * sum;
    return true;
  }
};

}  // namespace

struct StribeckDerivatives::Impl {
  explicit Impl(const Measurements& measurements)
      : data(measurements),
        cost(new StribeckCost{&data}) {
    for (std::size_t i = 0; i < data.size(); ++i) {
      residuals.emplace_back(internal::StribeckResidual::Create(data.speed[i], data.torque[i]));
    }
  }
  Measurements data;
  ceres::AutoDiffFirstOrderFunction<StribeckCost, StribeckParameters::kSize> cost;
  std::vector<std::unique_ptr<ceres::CostFunction>> residuals;
};

StribeckDerivatives::StribeckDerivatives(const Measurements& data)
    : impl_(std::make_unique<Impl>(data)) {}

StribeckDerivatives::~StribeckDerivatives() = default;

double StribeckDerivatives::CostAndGradient(const double* x, double* gradient) const {
  double cost = 0.0;
  impl_->cost.Evaluate(x, &cost, gradient);
  return cost;
}

Eigen::MatrixXd StribeckDerivatives::ResidualJacobian(const double* x) const {
  const Measurements& data = impl_->data;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(data.size()),
                                                   StribeckParameters::kSize);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const int offset = data.speed[i] > 0.0 ? 0 : 4;
    const double* block = x + offset;
    double residual = 0.0;
    double row[4];
    double* jacobians[] = {row};
    impl_->residuals[i]->Evaluate(&block, &residual, jacobians);
    for (int k = 0; k < 4; ++k) jacobian(static_cast<Eigen::Index>(i), offset + k) = row[k];
  }
  return jacobian;
}

}  // namespace frictune
