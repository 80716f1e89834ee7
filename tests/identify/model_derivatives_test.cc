#include "frictune/identify/model_derivatives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "frictune/identify/objective.h"
#include "frictune/optimize/box_problem.h"
#include "test_problems.h"

namespace frictune {
namespace {

// Automatic derivatives against central finite differences of the plain double-valued
// objective, at random points of the search box. The step h = 1e-6 relative gives a
// truncation error O(h^2) and a rounding error O(eps / h), both near 1e-10 relative to the
// derivative scale, so 1e-6 of that scale is a safe, still sharp, tolerance.
class ModelDerivativesTest : public ::testing::Test {
 protected:
  ModelDerivativesTest()
      : measurements_(testing::Table2Sweep()),
        data_(PrepareModelData(measurements_, model_)),
        bounds_(DefaultBounds(model_, ScaleOf(measurements_))),
        objective_(model_, data_),
        derivatives_(model_, data_) {}

  std::vector<double> RandomPoint(std::mt19937_64* rng) const {
    const ParameterLayout layout = model_.Layout(DataScale{});
    const std::vector<bool> log_scaled = layout.LogScaled();
    const std::vector<double> lo = ToSearchCoordinates(bounds_.lower, log_scaled),
                              hi = ToSearchCoordinates(bounds_.upper, log_scaled);
    std::vector<double> z(lo.size()), x(lo.size());
    // Log-uniform speeds cover the decades of the box; the rest uniform.
    for (std::size_t i = 0; i < z.size(); ++i) z[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(*rng);
    for (std::size_t i = 0; i < z.size(); ++i) {
      x[i] = log_scaled[i] ? std::exp(z[i]) : z[i];
    }
    return x;
  }

  static double Step(double value) { return 1e-6 * std::max(std::abs(value), 1e-3); }

  FrictionModel model_;
  Measurements measurements_;
  ModelData data_;
  ParameterBounds bounds_;
  ModelObjective objective_;
  ModelDerivatives derivatives_;
};

TEST_F(ModelDerivativesTest, ResidualJacobianEqualsCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> x = RandomPoint(&rng);
    const Eigen::MatrixXd jacobian = derivatives_.ResidualJacobian(x.data());
    for (int j = 0; j < model_.ParameterCount(); ++j) {
      std::vector<double> plus = x, minus = x;
      const double h = Step(x[j]);
      plus[j] += h;
      minus[j] -= h;
      const Eigen::VectorXd difference =
          (objective_.Residuals(plus.data()) - objective_.Residuals(minus.data())) / (2.0 * h);
      const double scale = std::max(1.0, difference.cwiseAbs().maxCoeff());
      EXPECT_LT((jacobian.col(j) - difference).cwiseAbs().maxCoeff(), 1e-6 * scale)
          << "trial " << trial << ", d e / d " << model_.ParameterNames()[j];
    }
  }
}

TEST_F(ModelDerivativesTest, CostGradientEqualsCentralDifferencesAtRandomPoints) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<double> x = RandomPoint(&rng);
    std::vector<double> gradient(x.size());
    const double cost = derivatives_.CostAndGradient(x.data(), gradient.data());
    EXPECT_NEAR(cost, objective_.Cost(x.data()), 1e-12 * cost);
    for (int j = 0; j < model_.ParameterCount(); ++j) {
      std::vector<double> plus = x, minus = x;
      const double h = Step(x[j]);
      plus[j] += h;
      minus[j] -= h;
      const double difference = (objective_.Cost(plus.data()) - objective_.Cost(minus.data())) / (2.0 * h);
      // Where a derivative is tiny beside J_e itself, the rounding of the two costs,
      // about eps J_e / h, dominates the difference quotient and widens the tolerance.
      const double rounding = 100.0 * std::numeric_limits<double>::epsilon() * cost / h;
      EXPECT_NEAR(gradient[j], difference, 1e-6 * std::max(1.0, std::abs(difference)) + rounding)
          << "trial " << trial << ", d J_e / d " << model_.ParameterNames()[j];
    }
  }
}

}  // namespace
}  // namespace frictune
