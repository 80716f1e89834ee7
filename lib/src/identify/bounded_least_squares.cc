#include "frictune/identify/bounded_least_squares.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace frictune {
namespace {

enum class State { kFree, kLower, kUpper };

// The smallest pivot of the Cholesky factorisation, relative to the largest, below which
// the free block counts as possibly rank-deficient: a condition number of about 1e10,
// far above rounding (1e-16) and far below any system the data determine well.
constexpr double kClearlyFullRank = 1e-10;

// Minimises over the free variables with the others held: G_FF x_F = g_F - G_FB x_B,
// written into `target` (x where a variable is held).
void SolveFree(const Eigen::MatrixXd& G, const Eigen::VectorXd& g,
               const std::vector<State>& state, const Eigen::VectorXd& x,
               Eigen::VectorXd* target) {
  // Work arrays and the decomposition, kept per thread: a profile evaluation of the
  // separable solver solves a few of these small systems, whose allocations would
  // otherwise cost more than the arithmetic.
  thread_local std::vector<int> free;
  thread_local Eigen::MatrixXd Gff;
  thread_local Eigen::VectorXd rhs, solution;
  thread_local Eigen::LDLT<Eigen::MatrixXd> cholesky;
  thread_local Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition;
  free.clear();
  for (int i = 0; i < static_cast<int>(state.size()); ++i) {
    if (state[i] == State::kFree) free.push_back(i);
  }
  *target = x;
  if (free.empty()) return;
  const int n = static_cast<int>(free.size());
  Gff.resize(n, n);
  rhs.resize(n);
  for (int r = 0; r < n; ++r) {
    rhs[r] = g[free[r]];
    for (int c = 0; c < static_cast<int>(state.size()); ++c) {
      if (state[c] != State::kFree) rhs[r] -= G(free[r], c) * x[c];
    }
    for (int c = 0; c < n; ++c) Gff(r, c) = G(free[r], free[c]);
  }
  // The Cholesky factorisation (LDL^T, pivoted) when the free block is clearly of full
  // rank, as whenever the data constrain every free variable: for these few unknowns it
  // costs a fraction of the orthogonal one. Otherwise the complete orthogonal
  // decomposition, whose minimum-norm solution leaves alone the directions the data do
  // not constrain.
  cholesky.compute(Gff);
  const Eigen::VectorXd& pivots = cholesky.vectorD();
  if (cholesky.info() == Eigen::Success &&
      pivots.minCoeff() > kClearlyFullRank * pivots.maxCoeff()) {
    solution = cholesky.solve(rhs);
  } else {
    decomposition.compute(Gff);
    solution = decomposition.solve(rhs);
  }
  for (int r = 0; r < n; ++r) (*target)[free[r]] = solution[r];
}

}  // namespace

Eigen::VectorXd BoundedLeastSquares(const Eigen::MatrixXd& G, const Eigen::VectorXd& g,
                                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const int n = static_cast<int>(g.size());
  thread_local std::vector<State> state;  // scratch, as in SolveFree
  thread_local Eigen::VectorXd target, product, w;
  // Start at the unconstrained minimum clipped into the box, with the clipped variables
  // on their bounds.
  state.assign(n, State::kFree);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  SolveFree(G, g, state, x, &target);
  x = target;
  for (int i = 0; i < n; ++i) {
    if (x[i] <= lower[i]) {
      x[i] = lower[i];
      state[i] = State::kLower;
    } else if (x[i] >= upper[i]) {
      x[i] = upper[i];
      state[i] = State::kUpper;
    }
  }
  const double scale = std::max(1.0, G.diagonal().cwiseAbs().maxCoeff());
  for (int iteration = 0; iteration < 10 * n + 10; ++iteration) {
    // Inner loop: minimise over the free set, stepping back to the box when the minimum
    // leaves it and holding the variable that hit its bound.
    for (int inner = 0; inner <= n; ++inner) {
      SolveFree(G, g, state, x, &target);
      double step = 1.0;
      int blocking = -1;
      for (int i = 0; i < n; ++i) {
        if (state[i] != State::kFree) continue;
        const double d = target[i] - x[i];
        if (target[i] < lower[i] && d < 0.0) {
          const double t = (lower[i] - x[i]) / d;
          if (t < step) step = t, blocking = i;
        } else if (target[i] > upper[i] && d > 0.0) {
          const double t = (upper[i] - x[i]) / d;
          if (t < step) step = t, blocking = i;
        }
      }
      x += std::max(step, 0.0) * (target - x);
      if (blocking < 0) break;
      const bool at_lower = target[blocking] < lower[blocking];
      x[blocking] = at_lower ? lower[blocking] : upper[blocking];
      state[blocking] = at_lower ? State::kLower : State::kUpper;
    }
    // KKT: the descent direction w = g - G x must point out of the box at every bound.
    product.noalias() = G * x;
    w = g - product;
    int release = -1;
    double worst = 1e-13 * scale * std::max(1.0, x.cwiseAbs().maxCoeff());
    for (int i = 0; i < n; ++i) {
      const double violation = state[i] == State::kLower   ? w[i]
                               : state[i] == State::kUpper ? -w[i]
                                                           : 0.0;
      if (violation > worst) {
        worst = violation;
        release = i;
      }
    }
    if (release < 0) break;
    state[release] = State::kFree;
  }
  return x;
}

}  // namespace frictune
