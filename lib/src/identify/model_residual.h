#pragma once

// Ceres adapters of the model's residuals, private to the library: Ceres stays out of the
// public headers.

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"
#include "frictune/identify/objective.h"

namespace frictune::internal {

// Derivatives in passes of this many parameters.
constexpr int kJetStride = 8;

// Whether a residual and its derivatives are finite. Residuals that are not (LuGre's
// bristle rate sigma0 |v| / g at a trial point where a branch's Stribeck magnitude g
// vanishes) make the optimiser's evaluation fail: Ceres then shortens its step, as it does
// on finding a non-finite value itself, but without printing the whole block.
inline bool Finite(double value) { return std::isfinite(value); }
template <typename Scalar, int N>
bool Finite(const ceres::Jet<Scalar, N>& value) {
  return std::isfinite(value.a) && value.v.allFinite();
}
template <typename T>
bool AllFinite(const T* values, std::size_t count) {
  return std::all_of(values, values + count, [](const T& v) { return Finite(v); });
}

// e_I of eq. (28) for rows begin .. begin + count - 1 of a static model, on the whole
// parameter vector: Ceres differentiates FrictionModel::Torque itself, the function the
// GA and NLopt evaluate.
struct RowResiduals {
  const FrictionModel* model;
  const ModelData* data;
  std::size_t begin;
  int count;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    for (int i = 0; i < count; ++i) {
      residuals[i] =
          T(data->torque[begin + i]) - model->Torque(parameters[0], data->samples[begin + i]);
    }
    return AllFinite(residuals, count);
  }
};

// Rows per residual block of a static model fitted without a robust loss: Ceres's
// overhead for a block and a call of its cost function (copying the parameters into
// jets, allocating their arrays, checking the results) is then paid once per this many
// rows rather than once per row.
constexpr int kRowsPerBlock = 64;

// What an evaluation of residuals that are not all finite gives: a failed evaluation (for
// the optimiser), or the values as they are (for the derivatives, which flag each
// parameter whose column is not finite).
enum class NonFinite { kFail, kKeep };

// e_I of every row, in order, for a dynamic model whose state runs along the rows.
struct LogResiduals {
  const FrictionModel* model;
  const ModelData* data;
  NonFinite non_finite;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    ModelResiduals(*model, parameters[0], *data, residuals);
    return non_finite == NonFinite::kKeep || AllFinite(residuals, data->size());
  }
};

inline ceres::CostFunction* MakeLogResiduals(const FrictionModel* model, const ModelData* data,
                                             NonFinite non_finite) {
  auto* cost = new ceres::DynamicAutoDiffCostFunction<LogResiduals, kJetStride>(
      new LogResiduals{model, data, non_finite});
  cost->AddParameterBlock(model->ParameterCount());
  cost->SetNumResiduals(static_cast<int>(data->size()));
  return cost;
}

// The residual blocks of `model` on `data` over the parameter block `p`: for a static
// model one per row when there is a robust loss (so that it acts on each row) and one per
// kRowsPerBlock rows otherwise, for a dynamic one a block for the whole log. `loss` (may
// be null) is shared, so the problem must not own it.
inline void AddModelResiduals(const FrictionModel* model, const ModelData* data, double* p,
                              ceres::LossFunction* loss, ceres::Problem* problem) {
  if (model->IsDynamic()) {
    problem->AddResidualBlock(MakeLogResiduals(model, data, NonFinite::kFail), loss, p);
    return;
  }
  const std::size_t rows = loss ? 1 : kRowsPerBlock;
  for (std::size_t begin = 0; begin < data->size(); begin += rows) {
    const int count = static_cast<int>(std::min(rows, data->size() - begin));
    auto* cost = new ceres::DynamicAutoDiffCostFunction<RowResiduals, kJetStride>(
        new RowResiduals{model, data, begin, count});
    cost->AddParameterBlock(model->ParameterCount());
    cost->SetNumResiduals(count);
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
