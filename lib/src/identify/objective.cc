#include "frictune/identify/objective.h"

#include <cmath>
#include <vector>

namespace frictune {
namespace {

// 1/2 sum (tau - Fc - (Fs - Fc) exp(-(v/vs)^2) - sigma v)^2 over one branch, with speed
// and torque given as magnitudes in the branch's direction.
double BranchCost(const Eigen::ArrayXd& speed, const Eigen::ArrayXd& torque,
                  const Eigen::ArrayXd& weight, const double* p) {
  if (speed.size() == 0) return 0.0;
  const double inverse_vs = 1.0 / p[2];
  // One fused expression: Eigen evaluates it lazily, without a temporary array.
  return 0.5 * (weight * (torque - p[0] - p[3] * speed -
                          (p[1] - p[0]) * (-(speed * inverse_vs).square()).exp())
                             .square())
                   .sum();
}

// Fills one branch's arrays, padded with zero-weight rows to a whole number of SIMD
// packets: Eigen then never falls back to the scalar exp for a remainder.
void FillBranch(const std::vector<double>& speed, const std::vector<double>& torque,
                Eigen::ArrayXd* speed_out, Eigen::ArrayXd* torque_out, Eigen::ArrayXd* weight) {
  constexpr int kPacket = Eigen::internal::packet_traits<double>::size;
  const Eigen::Index n = static_cast<Eigen::Index>(speed.size());
  const Eigen::Index padded = n == 0 ? 0 : (n + kPacket - 1) / kPacket * kPacket;
  speed_out->setOnes(padded);
  torque_out->setZero(padded);
  weight->setZero(padded);
  for (Eigen::Index i = 0; i < n; ++i) {
    (*speed_out)[i] = speed[i];
    (*torque_out)[i] = torque[i];
    (*weight)[i] = 1.0;
  }
}

}  // namespace

StribeckObjective::StribeckObjective(const Measurements& data)
    : speed_(data.speed), torque_(data.torque) {
  std::vector<double> vp, tp, vn, tn;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data.speed[i] > 0.0) {
      vp.push_back(data.speed[i]);
      tp.push_back(data.torque[i]);
    } else {
      vn.push_back(-data.speed[i]);
      tn.push_back(-data.torque[i]);
    }
  }
  FillBranch(vp, tp, &speed_pos_, &torque_pos_, &weight_pos_);
  FillBranch(vn, tn, &speed_neg_, &torque_neg_, &weight_neg_);
  rows_pos_ = vp.size();
  rows_neg_ = vn.size();
}

double StribeckObjective::Cost(const double* x) const {
  return BranchCost(speed_pos_, torque_pos_, weight_pos_, x) +
         BranchCost(speed_neg_, torque_neg_, weight_neg_, x + 4);
}

Eigen::VectorXd StribeckObjective::Residuals(const double* x) const {
  Eigen::VectorXd residuals(speed_.size());
  for (std::size_t i = 0; i < speed_.size(); ++i) {
    residuals[i] = torque_[i] - StribeckTorque(x, speed_[i]);
  }
  return residuals;
}

double StribeckObjective::Rms(const double* x) const {
  return std::sqrt(2.0 * Cost(x) / static_cast<double>(speed_.size()));
}

}  // namespace frictune
