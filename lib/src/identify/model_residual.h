#pragma once

// Ceres adapters of the model's residuals, private to the library: Ceres stays out of the
// public headers.

#include <ceres/ceres.h>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"
#include "frictune/identify/objective.h"

namespace frictune::internal {

// Derivatives in passes of this many parameters.
constexpr int kJetStride = 8;

// e_I of eq. (28) for one row of a static model, on the whole parameter vector: Ceres
// differentiates FrictionModel::Torque itself, the function the GA and NLopt evaluate.
struct RowResidual {
  const FrictionModel* model;
  FrictionSample sample;
  double torque;

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    residual[0] = T(torque) - model->Torque(parameters[0], sample);
    return true;
  }
};

// e_I of every row, in order, for a dynamic model whose state runs along the rows.
struct LogResiduals {
  const FrictionModel* model;
  const ModelData* data;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    ModelResiduals(*model, parameters[0], *data, residuals);
    return true;
  }
};

inline ceres::CostFunction* MakeLogResiduals(const FrictionModel* model, const ModelData* data) {
  auto* cost = new ceres::DynamicAutoDiffCostFunction<LogResiduals, kJetStride>(
      new LogResiduals{model, data});
  cost->AddParameterBlock(model->ParameterCount());
  cost->SetNumResiduals(static_cast<int>(data->size()));
  return cost;
}

// The residual blocks of `model` on `data` over the parameter block `p`: one per row for
// a static model (so a robust loss acts on each row), one for the whole log for a
// dynamic one. `loss` (may be null) is shared, so the problem must not own it.
inline void AddModelResiduals(const FrictionModel* model, const ModelData* data, double* p,
                              ceres::LossFunction* loss, ceres::Problem* problem) {
  if (model->IsDynamic()) {
    problem->AddResidualBlock(MakeLogResiduals(model, data), loss, p);
    return;
  }
  for (std::size_t i = 0; i < data->size(); ++i) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<RowResidual, kJetStride>(
        new RowResidual{model, data->samples[i], data->torque[i]});
    cost->AddParameterBlock(model->ParameterCount());
    cost->SetNumResiduals(1);
    problem->AddResidualBlock(cost, loss, p);
  }
}

// Problem options for problems built by AddModelResiduals: the caller keeps the loss.
inline ceres::Problem::Options ModelProblemOptions() {
  ceres::Problem::Options options;
  options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

}  // namespace frictune::internal
