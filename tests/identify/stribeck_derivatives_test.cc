#include "frictune/identify/stribeck_derivatives.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "frictune/identify/objective.h"
#include "test_problems.h"

namespace frictune {
namespace {

// Automatic derivatives against central finite differences of the plain double-valued
// objective, at random points of the search box. The step h = 1e-6 relative gives a
// truncation error O(h^2) and a rounding error O(eps / h), both near 1e-10 relative to the
// derivative scale, so 1e-6 of that scale is a safe, still sharp, tolerance.
class StribeckDerivativesTest : public ::testing::Test {
 protected:
  StribeckDerivativesTest()
      : data_(testing::Table2Sweep()), bounds_(DefaultStribeckBounds(data_)),
        objective_(data_), derivatives_(data_) {}

  StribeckParameters RandomPoint(std::mt19937_64* rng) const {
    StribeckParameters x;
    for (int i = 0; i < StribeckParameters::kSize; ++i) {
      // Log-uniform speeds cover the decades of the box; the rest uniform.
      const bool speed = i == StribeckParameters::kVsPos || i == StribeckParameters::kVsNeg;
      const double lo = speed ? std::log(bounds_.lower[i]) : bounds_.lower[i];
      const double hi = speed ? std::log(bounds_.upper[i]) : bounds_.upper[i];
      const double u = std::uniform_real_distribution<double>(lo, hi)(*rng);
      x[i] = speed ? std::exp(u) : u;
    }
    return x;
  }

  static double Step(double value) { return 1e-6 * std::max(std::abs(value), 1e-3); }

  Measurements data_;
  StribeckBounds bounds_;
  StribeckObjective objective_;
  StribeckDerivatives derivatives_;
};

TEST_F(StribeckDerivativesTest, ResidualJacobianEqualsCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const StribeckParameters x = RandomPoint(&rng);
    const Eigen::MatrixXd jacobian = derivatives_.ResidualJacobian(x.data());
    for (int j = 0; j < StribeckParameters::kSize; ++j) {
      StribeckParameters plus = x, minus = x;
      const double h = Step(x[j]);
      plus[j] += h;
      minus[j] -= h;
      const Eigen::VectorXd difference =
          (objective_.Residuals(plus.data()) - objective_.Residuals(minus.data())) / (2.0 * h);
      const double scale = std::max(1.0, difference.cwiseAbs().maxCoeff());
      EXPECT_LT((jacobian.col(j) - difference).cwiseAbs().maxCoeff(), 1e-6 * scale)
          << "trial " << trial << ", d e / d " << StribeckParameters::Names()[j];
    }
  }
}

TEST_F(StribeckDerivativesTest, CostGradientEqualsCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const StribeckParameters x = RandomPoint(&rng);
    double gradient[StribeckParameters::kSize];
    const double cost = derivatives_.CostAndGradient(x.data(), gradient);
    EXPECT_NEAR(cost, objective_.Cost(x.data()), 1e-12 * cost);
    for (int j = 0; j < StribeckParameters::kSize; ++j) {
      StribeckParameters plus = x, minus = x;
      const double h = Step(x[j]);
      plus[j] += h;
      minus[j] -= h;
      const double difference = (objective_.Cost(plus.data()) - objective_.Cost(minus.data())) / (2.0 * h);
      // Where a derivative is tiny beside J_e itself, the rounding of the two costs,
      // about eps J_e / h, dominates the difference quotient and widens the tolerance.
      const double rounding = 100.0 * std::numeric_limits<double>::epsilon() * cost / h;
      EXPECT_NEAR(gradient[j], difference, 1e-6 * std::max(1.0, std::abs(difference)) + rounding)
          << "trial " << trial << ", d J_e / d " << StribeckParameters::Names()[j];
    }
  }
}

}  // namespace
}  // namespace frictune
