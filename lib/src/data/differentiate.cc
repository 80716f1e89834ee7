#include "frictune/data/differentiate.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

namespace frictune {

std::vector<double> SmoothDerivative(const std::vector<double>& times,
                                     const std::vector<double>& values, int half_window) {
  const int n = static_cast<int>(times.size());
  if (n < 3 || values.size() != times.size() || half_window < 1) {
    throw std::invalid_argument("differentiation needs at least 3 samples of time and value");
  }
  for (int i = 1; i < n; ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("time must increase strictly to differentiate, while row " +
                                  std::to_string(i + 1) + " does not");
    }
  }
  std::vector<double> derivative(n);
  for (int i = 0; i < n; ++i) {
    const int from = std::max(0, i - half_window), to = std::min(n - 1, i + half_window);
    const int count = to - from + 1;
    // Centred on t_i, so the slope at t_i is the linear coefficient.
    Eigen::MatrixXd basis(count, count >= 3 ? 3 : 2);
    Eigen::VectorXd y(count);
    for (int k = 0; k < count; ++k) {
      const double dt = times[from + k] - times[i];
      basis(k, 0) = 1.0;
      basis(k, 1) = dt;
      if (basis.cols() == 3) basis(k, 2) = dt * dt;
      y[k] = values[from + k];
    }
    derivative[i] = basis.colPivHouseholderQr().solve(y)[1];
  }
  return derivative;
}

}  // namespace frictune
