#pragma once

#include <vector>

#include <Eigen/Core>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"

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
// Cost() is the hot path of every identifier. For the base model it takes a vectorised
// fast path (the two branches held apart as contiguous arrays so the exponential
// vectorises), which a test pins to FrictionModel::Torque; every other model evaluates
// the template row by row.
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
  bool HasPositive() const { return !branch_rows_[0].empty(); }
  bool HasNegative() const { return !branch_rows_[1].empty(); }
  int Blocks() const { return split_ ? 2 : 1; }

 private:
  // One branch's rows with its direction folded in, so both branches evaluate as
  //   |torque| - [Fc + (Fs - Fc) exp(-(v/vs)^2) + sigma |v|].
  struct FastBranch {
    Eigen::ArrayXd speed, speed_squared, torque, weight;
    Eigen::Index rows = 0;
    void Fill(const std::vector<double>& speeds, const std::vector<double>& torques);
    // 1/2 sum of squared residuals at the branch's [Fc, Fs, vs, sigma] = p[0..3].
    double Cost(const double* p) const;
  };
  double RowsCost(const std::vector<std::size_t>& rows, const double* p) const;

  FrictionModel model_;
  ModelData data_;
  bool split_;                                // the cost splits by branch
  std::vector<std::size_t> branch_rows_[2];   // rows of each branch
  std::vector<std::size_t> all_rows_;
  FastBranch fast_[2];                        // the base model's fast path
};

}  // namespace frictune
