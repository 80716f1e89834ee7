#pragma once

#include <vector>

#include <Eigen/Core>

#include "frictune/data/measurements.h"
#include "frictune/friction/stribeck.h"

namespace frictune {

// The identification objective of the paper, eqs. (28)-(30), for the asymmetric
// Stribeck model over one set of measurements.
//   e_I = torque_measured - T_f(x, speed)          eq. (28), [N*m]
//   J_e = 1/2 sum e_I^2                            eq. (29), [N^2*m^2]
//   f   = 1 / J_e                                  eq. (30), the GA's fitness
// Cost() is the hot path of every identifier: the two branches are held apart as
// contiguous arrays so the exponential vectorises.
class StribeckObjective {
 public:
  explicit StribeckObjective(const Measurements& data);

  // J_e of eq. (29) at parameters x (eight values, eq. (27) order).
  double Cost(const double* x) const;
  // Its term for one branch (0 positive, 1 negative), from that branch's four values of
  // x; Cost(x) is the sum of the two, positive first.
  double BranchCost(int branch, const double* x) const;
  // The same J_e with z[2] = ln vs_pos and z[6] = ln vs_neg, the coordinates in which
  // the GA searches the Stribeck speeds (they span decades).
  double CostWithLogStribeckSpeeds(const double* z) const;
  // Its term for one branch (0 positive, 1 negative), from that branch's four values;
  // CostWithLogStribeckSpeeds(z) is the sum of the two, positive first.
  double BranchCostWithLogStribeckSpeed(int branch, const double* z) const;
  // e_I of eq. (28) for every row, in the order of the measurements.
  Eigen::VectorXd Residuals(const double* x) const;
  // Root mean square of the residuals [N*m]: sqrt(2 J_e / N).
  double Rms(const double* x) const;

  std::size_t size() const { return speed_.size(); }
  bool HasPositive() const { return positive_.rows > 0; }
  bool HasNegative() const { return negative_.rows > 0; }

 private:
  // One branch's rows with its direction folded in, so both branches evaluate as
  //   |torque| - [Fc + (Fs - Fc) exp(-(v/vs)^2) + sigma |v|].
  struct Branch {
    Eigen::ArrayXd speed, speed_squared, torque, weight;
    Eigen::Index rows = 0;
    void Fill(const std::vector<double>& speeds, const std::vector<double>& torques);
    // 1/2 sum of squared residuals at the branch's [Fc, Fs, vs, sigma] = p[0..3]; vs
    // enters as 1 / vs^2.
    double Cost(const double* p, double inverse_vs_squared) const;
  };

  std::vector<double> speed_, torque_;  // all rows, in measurement order
  Branch positive_, negative_;
};

}  // namespace frictune
