#include "frictune/identify/objective.h"

#include <cmath>
#include <numeric>

namespace frictune {

std::vector<double> ModelResiduals(const FrictionModel& model, const std::vector<double>& params,
                                   const ModelData& data) {
  std::vector<double> residuals(data.size());
  ModelResiduals(model, params.data(), data, residuals.data());
  return residuals;
}

void ModelObjective::FastBranch::Fill(const std::vector<double>& speeds,
                                      const std::vector<double>& torques) {
  // Padded with zero-weight rows to whole SIMD packets, so Eigen never falls back to the
  // scalar exp for a remainder.
  constexpr Eigen::Index kPacket = Eigen::internal::packet_traits<double>::size;
  rows = static_cast<Eigen::Index>(speeds.size());
  const Eigen::Index padded = (rows + kPacket - 1) / kPacket * kPacket;
  speed.setOnes(padded);
  torque.setZero(padded);
  weight.setZero(padded);
  for (Eigen::Index i = 0; i < rows; ++i) {
    speed[i] = speeds[i];
    torque[i] = torques[i];
    weight[i] = 1.0;
  }
  speed_squared = speed.square();
}

double ModelObjective::FastBranch::Cost(const double* p) const {
  if (rows == 0) return 0.0;
  const double inverse_vs_squared = 1.0 / (p[2] * p[2]);
  // eq. (28) in the branch's direction, squared and summed as in eq. (29). One fused
  // expression: Eigen evaluates it lazily, without a temporary array.
  return 0.5 * (weight * (torque - p[0] - p[3] * speed -
                          (p[1] - p[0]) * (-inverse_vs_squared * speed_squared).exp())
                             .square())
                   .sum();
}

ModelObjective::ModelObjective(const FrictionModel& model, const ModelData& data)
    : model_(model), data_(data) {
  split_ = !model.Layout(DataScale{}).HasShared() && !model.IsDynamic();
  std::vector<double> speeds[2], torques[2];
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data.samples[i].speed;
    const int branch = v > 0.0 ? 0 : 1;
    const double direction = v > 0.0 ? 1.0 : -1.0;
    branch_rows_[branch].push_back(i);
    speeds[branch].push_back(direction * v);
    torques[branch].push_back(direction * data.torque[i]);
  }
  all_rows_.resize(data.size());
  std::iota(all_rows_.begin(), all_rows_.end(), std::size_t{0});
  if (model.IsBase()) {
    for (int b = 0; b < 2; ++b) fast_[b].Fill(speeds[b], torques[b]);
  }
}

double ModelObjective::RowsCost(const std::vector<std::size_t>& rows, const double* p) const {
  double sum = 0.0;
  for (std::size_t i : rows) {
    const double e = data_.torque[i] - model_.Torque(p, data_.samples[i]);
    sum += e * e;
  }
  return 0.5 * sum;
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
  if (model_.IsBase()) return fast_[block].Cost(p + StribeckParameters::kPerBranch * block);
  return RowsCost(branch_rows_[block], p);
}

double ModelObjective::Cost(const double* p) const {
  if (model_.IsDynamic()) return TemplateCost(p);
  if (!split_) return RowsCost(all_rows_, p);
  return BlockCost(0, p) + BlockCost(1, p);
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
