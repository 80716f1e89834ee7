#pragma once

#include <vector>

namespace frictune {

// A first estimate of the inertia J seen in a log, before any friction model is fitted:
// the linear least-squares fit of the torque on [sgn(v), v] of each branch and on the
// acceleration a (Coulomb, viscous and inertia terms; Eigen's pivoting QR). Coulomb plus
// viscous brackets the Stribeck curve of each branch, so what it leaves out is the
// Stribeck excess near zero speed, which a motion with both signs of acceleration at each
// speed (a sinusoid) keeps orthogonal to a; other motions may bias the estimate, which
// the inertia's default box (friction/effects/inertia.cc) allows for.
struct InertiaEstimate {
  double value = 0.0;  // J_hat [kg*m^2]; 0 when not identified
  // Of value, from the residual of the fit [kg*m^2]; infinite when the acceleration does
  // not vary independently of the friction columns (zero, constant per branch, too few
  // rows), so J cannot be estimated.
  double standard_error = 0.0;
};
// `speed` [rad/s], `acceleration` [rad/s^2] and `torque` [N*m] have one value per row;
// throws std::invalid_argument when their sizes differ.
InertiaEstimate EstimateInertia(const std::vector<double>& speed,
                                const std::vector<double>& acceleration,
                                const std::vector<double>& torque);

}  // namespace frictune
