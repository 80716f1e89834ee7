#include "frictune/identify/objective.h"

#include <cmath>

namespace frictune {

void StribeckObjective::Branch::Fill(const std::vector<double>& speeds,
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

double StribeckObjective::Branch::Cost(const double* p, double inverse_vs_squared) const {
  if (rows == 0) return 0.0;
  // eq. (28) in the branch's direction, squared and summed as in eq. (29). One fused
  // expression: Eigen evaluates it lazily, without a temporary array.
  return 0.5 * (weight * (torque - p[0] - p[3] * speed -
                          (p[1] - p[0]) * (-inverse_vs_squared * speed_squared).exp())
                             .square())
                   .sum();
}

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
  positive_.Fill(vp, tp);
  negative_.Fill(vn, tn);
}

double StribeckObjective::Cost(const double* x) const {
  return BranchCost(0, x) + BranchCost(1, x);
}

double StribeckObjective::BranchCost(int branch, const double* x) const {
  const double* p = x + 4 * branch;
  return (branch == 0 ? positive_ : negative_).Cost(p, 1.0 / (p[2] * p[2]));
}

double StribeckObjective::CostWithLogStribeckSpeeds(const double* z) const {
  return BranchCostWithLogStribeckSpeed(0, z) + BranchCostWithLogStribeckSpeed(1, z);
}

double StribeckObjective::BranchCostWithLogStribeckSpeed(int branch, const double* z) const {
  const double* p = z + 4 * branch;
  return (branch == 0 ? positive_ : negative_).Cost(p, std::exp(-2.0 * p[2]));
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
