#include "frictune/identify/objective.h"

#include <cmath>

namespace frictune {

std::vector<double> ModelResiduals(const FrictionModel& model, const std::vector<double>& params,
                                   const ModelData& data) {
  std::vector<double> residuals(data.size());
  ModelResiduals(model, params.data(), data, residuals.data());
  return residuals;
}

ModelObjective::ModelObjective(const FrictionModel& model, const ModelData& data)
    : model_(model), data_(data), offsets_(model) {
  split_ = !model.Layout(DataScale{}).HasShared() && !model.IsDynamic();
  std::vector<std::size_t> rows[2];
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data.samples[i].speed;
    if (v == 0.0) {
      rest_cost_ += 0.5 * data.torque[i] * data.torque[i];
    } else {
      rows[v > 0.0 ? 0 : 1].push_back(i);
    }
  }
  for (int b = 0; b < 2; ++b) fast_[b] = VectorisedBranch(b, rows[b], data, model);
}

double ModelObjective::TemplateCost(const double* p) const {
  double sum = 0.0;
  FrictionState<double> state;
  for (std::size_t i = 0; i < data_.size(); ++i) {
    const double e = data_.torque[i] - model_.Torque(p, data_.samples[i], &state);
    sum += e * e;
  }
  return 0.5 * sum;
}

double ModelObjective::BlockCost(int block, const double* p) const {
  if (!split_) return Cost(p);
  // The rows at rest count in the last block, so the blocks sum to the cost.
  const double rest = block == 1 ? rest_cost_ : 0.0;
  if (model_.IsBase()) {
    return fast_[block].BaseCost(p + StribeckParameters::kPerBranch * block) + rest;
  }
  return fast_[block].StaticCost(offsets_, p) + rest;
}

double ModelObjective::Cost(const double* p) const {
  if (model_.IsDynamic()) return TemplateCost(p);
  if (split_) return BlockCost(0, p) + BlockCost(1, p);
  return fast_[0].StaticCost(offsets_, p) + fast_[1].StaticCost(offsets_, p) + rest_cost_;
}

Eigen::VectorXd ModelObjective::Residuals(const double* p) const {
  Eigen::VectorXd residuals(static_cast<Eigen::Index>(data_.size()));
  ModelResiduals(model_, p, data_, residuals.data());
  return residuals;
}

double ModelObjective::Rms(const double* p) const {
  return std::sqrt(2.0 * Cost(p) / static_cast<double>(data_.size()));
}

}  // namespace frictune
