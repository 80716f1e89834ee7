#include "frictune/identify/bounded_least_squares.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>

namespace frictune {
namespace {

Eigen::MatrixXd RandomMatrix(int rows, int columns, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::MatrixXd a(rows, columns);
  for (int j = 0; j < columns; ++j) {
    for (int i = 0; i < rows; ++i) a(i, j) = normal(rng);
  }
  return a;
}

Eigen::VectorXd Solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  return BoundedLeastSquares(a.transpose() * a, a.transpose() * b, lower, upper);
}

double HalfSquaredResidual(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& x) {
  return 0.5 * (a * x - b).squaredNorm();
}

// The box minimum by brute force: every assignment of each variable to free, its lower
// or its upper bound, the free ones solved by an orthogonal factorisation of the columns
// themselves (not the normal equations), the best feasible one kept. For a convex
// problem of full column rank the minimum is one of them.
Eigen::VectorXd BruteForce(const Eigen::MatrixXd& a, const Eigen::VectorXd& b,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const int n = static_cast<int>(a.cols());
  int assignments = 1;
  for (int i = 0; i < n; ++i) assignments *= 3;
  Eigen::VectorXd best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int code = 0; code < assignments; ++code) {
    Eigen::VectorXd x(n);
    std::vector<int> free;
    for (int i = 0, c = code; i < n; ++i, c /= 3) {
      if (c % 3 == 0) free.push_back(i);
      x[i] = c % 3 == 1 ? lower[i] : upper[i];
    }
    Eigen::VectorXd rest = b;
    for (int i = 0; i < n; ++i) {
      if (std::find(free.begin(), free.end(), i) == free.end()) rest -= a.col(i) * x[i];
    }
    Eigen::MatrixXd columns(a.rows(), static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k) columns.col(k) = a.col(free[k]);
    Eigen::VectorXd solution;  // none when every variable is held
    if (!free.empty()) solution = columns.colPivHouseholderQr().solve(rest);
    bool feasible = true;
    for (std::size_t k = 0; k < free.size(); ++k) {
      x[free[k]] = solution[k];
      feasible &= solution[k] >= lower[free[k]] && solution[k] <= upper[free[k]];
    }
    if (!feasible) continue;
    const double cost = HalfSquaredResidual(a, b, x);
    if (cost < best_cost) {
      best_cost = cost;
      best = x;
    }
  }
  return best;
}

TEST(BoundedLeastSquares, IsTheLeastSquaresSolutionWhenNoBoundBinds) {
  std::mt19937_64 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd a = RandomMatrix(30, 4, rng);
    const Eigen::VectorXd b = RandomMatrix(30, 1, rng);
    const Eigen::VectorXd wide = Eigen::VectorXd::Constant(4, 1e6);
    const Eigen::VectorXd expected = a.colPivHouseholderQr().solve(b);
    const Eigen::VectorXd x = Solve(a, b, -wide, wide);
    // Random columns of 30 rows: a condition number of a few, so both solutions agree
    // to a few thousand rounding errors (1e-12 relative) at most.
    EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm()) << "trial " << trial;
  }
}

TEST(BoundedLeastSquares, FindsTheBoxMinimumOfBruteForce) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int with_bounds_held = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 3;
    const Eigen::MatrixXd a = RandomMatrix(12, n, rng);
    const Eigen::VectorXd b = 2.0 * RandomMatrix(12, 1, rng);
    Eigen::VectorXd lower(n), upper(n);
    for (int i = 0; i < n; ++i) {
      lower[i] = -unit(rng);
      upper[i] = lower[i] + 0.2 + unit(rng);
    }
    const Eigen::VectorXd expected = BruteForce(a, b, lower, upper);
    const Eigen::VectorXd x = Solve(a, b, lower, upper);
    ASSERT_EQ(expected.size(), n);
    EXPECT_LE(HalfSquaredResidual(a, b, x),
              HalfSquaredResidual(a, b, expected) * (1.0 + 1e-12) + 1e-15)
        << "trial " << trial;
    EXPECT_LT((x - expected).norm(), 1e-9) << "trial " << trial;
    EXPECT_TRUE(((x - lower).array() >= 0.0).all() && ((upper - x).array() >= 0.0).all());
    with_bounds_held += ((x - lower).array() == 0.0).any() || ((upper - x).array() == 0.0).any();
  }
  // The boxes are tight enough that most minima hold a variable on a bound.
  EXPECT_GT(with_bounds_held, 100);
}

// Two proportional columns, a and 2 a, leave x0 + 2 x1 determined and the direction
// (2, -1) free: the minimum-norm solution is the multiple of (1, 2) that gives the sum,
// x0 = s / 5 and x1 = 2 s / 5. The sum s and the third coefficient come from the problem
// with the column once. `off_proportion` is added to the second column, times random
// values; `tolerance` is relative.
void ExpectTheMinimumNormSolution(double off_proportion, double tolerance) {
  std::mt19937_64 rng(3);
  const Eigen::MatrixXd distinct = RandomMatrix(20, 2, rng);
  const Eigen::VectorXd b = RandomMatrix(20, 1, rng);
  Eigen::MatrixXd columns(20, 3);
  columns << distinct.col(0), 2.0 * distinct.col(0) + off_proportion * RandomMatrix(20, 1, rng),
      distinct.col(1);
  const Eigen::VectorXd reduced = distinct.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(3, 1e6);
  const Eigen::VectorXd x = Solve(columns, b, -wide, wide);
  EXPECT_NEAR(x[0], 0.2 * reduced[0], tolerance * std::abs(reduced[0]));
  EXPECT_NEAR(x[1], 0.4 * reduced[0], tolerance * std::abs(reduced[0]));
  EXPECT_NEAR(x[2], reduced[1], tolerance * std::abs(reduced[1]));
}

TEST(BoundedLeastSquares, TakesTheMinimumNormSolutionWhenTheDataLeaveADirectionFree) {
  ExpectTheMinimumNormSolution(0.0, 1e-9);
}

// The second column off proportion by 1e-9 of its size: the normal equations, whose
// condition number is then about 1e18, do not determine the direction (2, -1) beyond
// rounding, which the solution must not follow.
TEST(BoundedLeastSquares, LeavesAloneADirectionTheDataBarelyConstrain) {
  ExpectTheMinimumNormSolution(1e-9, 1e-6);
}

TEST(BoundedLeastSquares, AColumnOfZerosGetsZero) {
  std::mt19937_64 rng(4);
  Eigen::MatrixXd a = RandomMatrix(15, 3, rng);
  a.col(1).setZero();
  const Eigen::VectorXd b = RandomMatrix(15, 1, rng);
  const Eigen::VectorXd wide = Eigen::VectorXd::Constant(3, 1e6);
  const Eigen::VectorXd x = Solve(a, b, -wide, wide);
  EXPECT_NEAR(x[1], 0.0, 1e-12);
  Eigen::MatrixXd others(15, 2);
  others << a.col(0), a.col(2);
  const Eigen::VectorXd expected = others.colPivHouseholderQr().solve(b);
  EXPECT_NEAR(x[0], expected[0], 1e-12 * expected.norm());
  EXPECT_NEAR(x[2], expected[1], 1e-12 * expected.norm());
}

}  // namespace
}  // namespace frictune
