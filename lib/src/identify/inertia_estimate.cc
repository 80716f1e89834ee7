#include "frictune/identify/inertia_estimate.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace frictune {

InertiaEstimate EstimateInertia(const std::vector<double>& speed,
                                const std::vector<double>& acceleration,
                                const std::vector<double>& torque) {
  if (acceleration.size() != speed.size() || torque.size() != speed.size()) {
    throw std::invalid_argument("EstimateInertia: " + std::to_string(speed.size()) + " speeds, " +
                                std::to_string(acceleration.size()) + " accelerations and " +
                                std::to_string(torque.size()) + " torques");
  }
  const Eigen::Index n = static_cast<Eigen::Index>(speed.size());
  // The friction columns: Coulomb and viscous of the positive, then the negative branch.
  Eigen::MatrixXd friction = Eigen::MatrixXd::Zero(n, 4);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (speed[i] == 0.0) continue;
    const int column = speed[i] > 0.0 ? 0 : 2;
    friction(i, column) = speed[i] > 0.0 ? 1.0 : -1.0;
    friction(i, column + 1) = speed[i];
  }
  const Eigen::Map<const Eigen::VectorXd> a(acceleration.data(), n), tau(torque.data(), n);
  // J from the parts of a and of the torque that the friction columns do not explain
  // (Frisch-Waugh-Lovell: the same J as the joint least-squares fit of all five columns).
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(friction);
  const Eigen::VectorXd a_free = a - friction * qr.solve(a);
  const Eigen::VectorXd tau_free = tau - friction * qr.solve(tau);
  InertiaEstimate estimate;
  const Eigen::Index dof = n - qr.rank() - 1;
  // Relative to a's own size, a free part at rounding level is no variation at all.
  const double free_norm = a_free.norm();
  if (dof < 1 || !(free_norm > 1e-9 * a.norm())) {
    estimate.standard_error = std::numeric_limits<double>::infinity();
    return estimate;
  }
  estimate.value = a_free.dot(tau_free) / (free_norm * free_norm);
  const double residual = (tau_free - estimate.value * a_free).norm();
  estimate.standard_error = residual / std::sqrt(static_cast<double>(dof)) / free_norm;
  return estimate;
}

}  // namespace frictune
