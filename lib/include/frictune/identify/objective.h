#pragma once

#include <vector>

#include <Eigen/Core>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"
#include "frictune/identify/vectorised_branch.h"

namespace frictune {

// e_I of eq. (28) for every row, in the data's order: measured torque minus the model's
// torque, with a dynamic model's state carried along the rows.
template <typename T>
void ModelResiduals(const FrictionModel& model, const T* params, const ModelData& data,
                    T* residuals) {
  FrictionState<T> state;
  for (std::size_t i = 0; i < data.size(); ++i) {
    residuals[i] = T(data.torque[i]) - model.Torque(params, data.samples[i], &state);
  }
}
std::vector<double> ModelResiduals(const FrictionModel& model, const std::vector<double>& params,
                                   const ModelData& data);

// The identification objective of the paper, eqs. (28)-(30), for any friction model:
//   e_I = torque_measured - T_f(x, sample)          eq. (28), [N*m]
//   J_e = 1/2 sum e_I^2                             eq. (29), [N^2*m^2]
// Cost() is the hot path of every identifier. A static model (every model but LuGre)
// takes a vectorised fast path, its two branches held apart as contiguous arrays
// (vectorised_branch.h), which a test pins to FrictionModel::Torque; LuGre's bristle
// state runs along the rows, so a dynamic model evaluates the template row by row.
class ModelObjective {
 public:
  ModelObjective(const FrictionModel& model, const ModelData& data);

  // J_e of eq. (29) at parameters p (the model's layout order).
  double Cost(const double* p) const;
  // Its term over the rows of cost block b of ParameterLayout::CostBlocks(): with no
  // shared parameter, block 0 is the positive branch and block 1 the negative; otherwise
  // block 0 is every row. Cost(p) is the sum of the blocks' terms, in order.
  double BlockCost(int block, const double* p) const;
  // J_e by the template alone, for the test that pins the fast path.
  double TemplateCost(const double* p) const;
  Eigen::VectorXd Residuals(const double* p) const;
  // Root mean square of the residuals [N*m]: sqrt(2 J_e / N).
  double Rms(const double* p) const;

  const FrictionModel& model() const { return model_; }
  const ModelData& data() const { return data_; }
  std::size_t size() const { return data_.size(); }
  bool HasPositive() const { return fast_[0].rows() > 0; }
  bool HasNegative() const { return fast_[1].rows() > 0; }
  int Blocks() const { return split_ ? 2 : 1; }

 private:
  FrictionModel model_;
  ModelData data_;
  bool split_;                   // the cost splits by branch
  StaticEffectOffsets offsets_;  // of a static model's effects
  VectorisedBranch fast_[2];     // a static model's fast path, one per branch
  double rest_cost_ = 0.0;       // of the rows at zero speed, where a static model is 0
};

}  // namespace frictune
