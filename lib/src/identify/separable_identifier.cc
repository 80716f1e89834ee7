#include "frictune/identify/separable_identifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <boost/math/tools/minima.hpp>

namespace frictune {
namespace {

// One branch: speeds and torques as magnitudes in the branch's direction, the sums that
// do not depend on vs, and the box of its linear parameters theta = (Fc, Fs, sigma).
struct Branch {
  Eigen::ArrayXd speed, torque, minus_speed_squared;
  double rows = 0.0, sum_speed = 0.0, sum_speed_squared = 0.0, sum_torque = 0.0,
         sum_speed_torque = 0.0, sum_torque_squared = 0.0;
  Eigen::Vector3d lower, upper;
};

// At most 3 x 3, on the stack: the solve runs 27 times per Stribeck speed.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

struct LinearFit {
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();
  double cost = std::numeric_limits<double>::infinity();  // 1/2 sum e^2 of the branch
};

// Exact minimum of 1/2 |A theta - t|^2 over lower <= theta <= upper, with the normal
// equations G = A^T A and b = A^T t. The problem is convex, so its minimum is the
// unconstrained minimum of some face of the box: every face (each variable free, at its
// lower or at its upper bound: 27 of them) is solved and the best feasible one kept. A
// face whose free subsystem is singular is skipped: its minimum is also reached on a
// smaller face, where the direction that does not matter is pinned to a bound.
LinearFit BoundedLeastSquares(const Eigen::Matrix3d& G, const Eigen::Vector3d& b,
                              double torque_squares, const Eigen::Vector3d& lower,
                              const Eigen::Vector3d& upper) {
  auto cost_of = [&](const Eigen::Vector3d& theta) {
    return 0.5 * (torque_squares - 2.0 * b.dot(theta) + theta.dot(G * theta));
  };
  LinearFit best;
  for (int face = 0; face < 27; ++face) {
    int state[3] = {face % 3, face / 3 % 3, face / 9};  // 0 free, 1 at lower, 2 at upper
    Eigen::Vector3d theta;
    int free_index[3];
    int free_count = 0;
    for (int k = 0; k < 3; ++k) {
      if (state[k] == 0) {
        free_index[free_count++] = k;
        theta[k] = 0.0;
      } else {
        theta[k] = state[k] == 1 ? lower[k] : upper[k];
      }
    }
    if (free_count > 0) {
      SmallMatrix Gff(free_count, free_count);
      SmallVector rhs(free_count);
      for (int r = 0; r < free_count; ++r) {
        rhs[r] = b[free_index[r]];
        for (int k = 0; k < 3; ++k) {
          if (state[k] != 0) rhs[r] -= G(free_index[r], k) * theta[k];
        }
        for (int c = 0; c < free_count; ++c) Gff(r, c) = G(free_index[r], free_index[c]);
      }
      const Eigen::LDLT<SmallMatrix> ldlt(Gff);
      const double smallest_pivot = ldlt.vectorD().cwiseAbs().minCoeff();
      if (ldlt.info() != Eigen::Success || !(smallest_pivot > 1e-13 * G.diagonal().maxCoeff())) {
        continue;
      }
      const SmallVector solution = ldlt.solve(rhs);
      bool feasible = true;
      for (int r = 0; r < free_count; ++r) {
        const int k = free_index[r];
        theta[k] = solution[r];
        feasible = feasible && theta[k] >= lower[k] && theta[k] <= upper[k];
      }
      if (!feasible) continue;
    }
    const double cost = cost_of(theta);
    if (cost < best.cost) {
      best.theta = theta;
      best.cost = cost;
    }
    // The unconstrained minimum, when inside the box, is the constrained one.
    if (face == 0 && free_count == 3) return best;
  }
  return best;
}

// Profile of the branch's J_e over the Stribeck speed: the best linear fit at vs. The
// normal equations of the columns [1 - g, g, v] need only four sums over g; the rest
// are fixed per branch.
LinearFit Profile(const Branch& branch, double vs) {
  const Eigen::ArrayXd g = (branch.minus_speed_squared * (1.0 / (vs * vs))).exp();
  const double sum_g = g.sum(), sum_gg = g.square().sum();
  const double sum_gv = (g * branch.speed).sum(), sum_gt = (g * branch.torque).sum();
  Eigen::Matrix3d G;
  G(0, 0) = branch.rows - 2.0 * sum_g + sum_gg;
  G(0, 1) = sum_g - sum_gg;
  G(0, 2) = branch.sum_speed - sum_gv;
  G(1, 1) = sum_gg;
  G(1, 2) = sum_gv;
  G(2, 2) = branch.sum_speed_squared;
  G(1, 0) = G(0, 1);
  G(2, 0) = G(0, 2);
  G(2, 1) = G(1, 2);
  const Eigen::Vector3d b(branch.sum_torque - sum_gt, sum_gt, branch.sum_speed_torque);
  LinearFit fit = BoundedLeastSquares(G, b, branch.sum_torque_squared, branch.lower, branch.upper);
  // The quadratic form ranks the faces, but it cancels sum |T|^2 down to J_e (a factor
  // of 1e5 on the Table 2 sweep); the residuals themselves give the profile Brent
  // minimises to full precision.
  fit.cost = 0.5 * (branch.torque - fit.theta[0] * (1.0 - g) - fit.theta[1] * g -
                    fit.theta[2] * branch.speed)
                       .square()
                       .sum();
  return fit;
}

struct BranchResult {
  double params[4];
  std::int64_t evaluations = 0;
};

BranchResult SolveBranch(const Branch& branch, double vs_lower, double vs_upper,
                         const SeparableIdentifier::Options& options) {
  BranchResult result;
  const int n = options.scan_points;
  const double log_lower = std::log(vs_lower), log_upper = std::log(vs_upper);
  const double step = (log_upper - log_lower) / (n - 1);
  std::vector<double> scan(n);
  for (int k = 0; k < n; ++k) scan[k] = Profile(branch, std::exp(log_lower + k * step)).cost;
  result.evaluations = n;

  auto profile_cost = [&](double log_vs) {
    ++result.evaluations;
    return Profile(branch, std::exp(log_vs)).cost;
  };
  double best_log_vs = log_lower;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    // Strict on the left, so a plateau (vs far below or above every speed, where the
    // profile no longer changes) counts once, not at every point.
    const bool left_higher = k == 0 || scan[k] < scan[k - 1];
    const bool right_higher = k == n - 1 || scan[k] <= scan[k + 1];
    if (!(left_higher && right_higher)) continue;
    double log_vs = log_lower + k * step;
    double cost = scan[k];
    const double from = log_lower + std::max(k - 1, 0) * step;
    const double to = log_lower + std::min(k + 1, n - 1) * step;
    std::uintmax_t iterations = options.brent_iterations;
    const auto [x, f] = boost::math::tools::brent_find_minima(
        profile_cost, from, to, std::numeric_limits<double>::digits / 2, iterations);
    if (f < cost) {
      log_vs = x;
      cost = f;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best_log_vs = log_vs;
    }
  }
  const double vs = std::exp(best_log_vs);
  const LinearFit linear = Profile(branch, vs);
  result.params[0] = linear.theta[0];
  result.params[1] = linear.theta[1];
  result.params[2] = vs;
  result.params[3] = linear.theta[2];
  return result;
}

}  // namespace

SeparableIdentifier::SeparableIdentifier(Options options) : options_(options) {
  if (options_.scan_points < 3) {
    throw std::invalid_argument("separable scan_points must be >= 3, while a value of " +
                                std::to_string(options_.scan_points) + " was detected");
  }
  if (options_.brent_iterations < 1) {
    throw std::invalid_argument("separable brent_iterations must be >= 1, while a value of " +
                                std::to_string(options_.brent_iterations) + " was detected");
  }
}

Fit SeparableIdentifier::Identify(const IdentifyProblem& problem) const {
  problem.bounds.Validate();
  const auto started = std::chrono::steady_clock::now();
  const Measurements& data = *problem.data;
  const StribeckBounds& bounds = problem.bounds;
  Fit fit;
  fit.method = Name();
  fit.bounds = bounds;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    fit.params[i] = 0.5 * (bounds.lower[i] + bounds.upper[i]);
  }
  FitStage stage;
  stage.method = Name();
  stage.termination = "EXACT";
  stage.message = "linear least squares per Stribeck speed, " +
                  std::to_string(options_.scan_points) +
                  "-point log scan of vs per branch, Brent on each local minimum";
  for (int offset : {0, 4}) {
    const double direction = offset == 0 ? 1.0 : -1.0;
    std::vector<double> speed, torque;
    for (std::size_t i = 0; i < data.size(); ++i) {
      if (data.speed[i] * direction > 0.0) {
        speed.push_back(data.speed[i] * direction);
        torque.push_back(data.torque[i] * direction);
      }
    }
    if (speed.empty()) continue;
    Branch branch;
    branch.speed = Eigen::Map<const Eigen::ArrayXd>(speed.data(), speed.size());
    branch.torque = Eigen::Map<const Eigen::ArrayXd>(torque.data(), torque.size());
    branch.minus_speed_squared = -branch.speed.square();
    branch.rows = static_cast<double>(speed.size());
    branch.sum_speed = branch.speed.sum();
    branch.sum_speed_squared = branch.speed.square().sum();
    branch.sum_torque = branch.torque.sum();
    branch.sum_speed_torque = (branch.speed * branch.torque).sum();
    branch.sum_torque_squared = branch.torque.square().sum();
    branch.lower << bounds.lower[offset], bounds.lower[offset + 1], bounds.lower[offset + 3];
    branch.upper << bounds.upper[offset], bounds.upper[offset + 1], bounds.upper[offset + 3];
    const BranchResult result =
        SolveBranch(branch, bounds.lower[offset + 2], bounds.upper[offset + 2], options_);
    std::copy(result.params, result.params + 4, fit.params.data() + offset);
    stage.evaluations += result.evaluations;
  }
  stage.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  ScoreFit(data, &fit);
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
