#pragma once

#include <Eigen/Core>

namespace frictune {

// The exact minimum of 1/2 |A x - b|^2 over lower <= x <= upper, from the normal
// equations G = A^T A and g = A^T b, by a primal active-set method (Lawson and Hanson,
// Solving Least Squares Problems, 1974, ch. 23, generalised to two-sided bounds as in
// Stark and Parker's BVLS, Computational Statistics 10, 1995). The problem is convex, so
// the point where the Karush-Kuhn-Tucker conditions hold is the global minimum. A
// direction that the data do not constrain (G singular) takes the minimum-norm solution.
// Returns x.
Eigen::VectorXd BoundedLeastSquares(const Eigen::MatrixXd& G, const Eigen::VectorXd& g,
                                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

}  // namespace frictune
