#include "frictune/identify/separable_identifier.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <ceres/jet.h>
#include <boost/math/tools/minima.hpp>

#include "frictune/identify/bounded_least_squares.h"
#include "frictune/optimize/box_problem.h"

namespace frictune {
namespace {

// Linear parameters differentiated per pass over the rows.
constexpr int kChunk = 4;
using Jet = ceres::Jet<double, kChunk>;

// One variable-projection problem: rows, the model's parameters split into the
// non-linear ones searched and the linear ones solved, and the box.
struct Projection {
  const FrictionModel* model = nullptr;
  const ModelData* data = nullptr;
  std::vector<std::size_t> rows;
  std::vector<int> nonlinear, linear;
  std::vector<bool> log_scale;  // of each non-linear parameter
  Eigen::VectorXd lower, upper;  // of the linear ones
  std::vector<double> point;     // the full vector; entries outside the problem held
  std::int64_t evaluations = 0;
  // Work arrays of Profile, kept from one evaluation to the next: their sizes do not
  // change, and allocating them each time cost about a tenth of the solver's time.
  Eigen::MatrixXd A, G;
  Eigen::VectorXd b, g, fitted;
  std::vector<Jet> jets;

  // J_e over the rows at the non-linear parameters u (search coordinates), with the
  // best linear ones written into `point`.
  double Profile(const double* u) {
    ++evaluations;
    for (std::size_t k = 0; k < nonlinear.size(); ++k) {
      point[nonlinear[k]] = log_scale[k] ? std::exp(u[k]) : u[k];
    }
    const int m = static_cast<int>(linear.size());
    const auto n = static_cast<Eigen::Index>(rows.size());
    // The torque is linear in the linear parameters, so with them at 0 its value is the
    // offset and its derivatives (jets seeded on kChunk linear parameters at a time) are
    // the columns of the design matrix, exactly.
    A.resize(n, m);
    b.resize(n);
    jets.resize(point.size());
    for (std::size_t i = 0; i < point.size(); ++i) jets[i] = Jet(point[i]);
    for (int first = 0; first < std::max(m, 1); first += kChunk) {
      for (int j = 0; j < m; ++j) {
        jets[linear[j]] = j >= first && j < first + kChunk ? Jet(0.0, j - first) : Jet(0.0);
      }
      for (Eigen::Index r = 0; r < n; ++r) {
        const Jet torque = model->Torque(jets.data(), data->samples[rows[r]]);
        if (first == 0) b[r] = data->torque[rows[r]] - torque.a;
        for (int j = first; j < std::min(m, first + kChunk); ++j) A(r, j) = torque.v[j - first];
      }
    }
    // A coefficient-wise product: for these few columns Eigen's blocked GEMM (which forks
    // threads wherever Eigen is built with OpenMP) costs more than the product itself.
    G.noalias() = A.transpose().lazyProduct(A);
    g.noalias() = A.transpose() * b;
    const Eigen::VectorXd theta = BoundedLeastSquares(G, g, lower, upper);
    for (int j = 0; j < m; ++j) point[linear[j]] = theta[j];
    // The residuals themselves, not the quadratic form, which cancels sum |T|^2 down to
    // J_e and would lose digits Brent needs.
    fitted.noalias() = A * theta;
    return 0.5 * (b - fitted).squaredNorm();
  }
};

// The profile along non-linear parameter d of u over [lower, upper], the others held: a
// scan of `points` values, then Brent's method on every local minimum of the scan. Leaves
// u[d] at the best value found and returns its J_e.
double MinimizeAlong(Projection* projection, std::vector<double>* u, std::size_t d, double lower,
                     double upper, int points, const SeparableIdentifier::Options& options) {
  const int n = points;
  const double step = (upper - lower) / (n - 1);
  auto profile = [projection, u, d](double x) {
    (*u)[d] = x;
    return projection->Profile(u->data());
  };
  std::vector<double> scan(n);
  for (int k = 0; k < n; ++k) scan[k] = profile(lower + k * step);
  double best_u = lower;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    // Strict on the left, so a plateau (vs far below or above every speed, where the
    // profile no longer changes) counts once, not at every point.
    const bool left_higher = k == 0 || scan[k] < scan[k - 1];
    const bool right_higher = k == n - 1 || scan[k] <= scan[k + 1];
    if (!(left_higher && right_higher)) continue;
    double x = lower + k * step;
    double cost = scan[k];
    std::uintmax_t iterations = options.brent_iterations;
    const auto [refined, f] = boost::math::tools::brent_find_minima(
        profile, lower + std::max(k - 1, 0) * step, lower + std::min(k + 1, n - 1) * step,
        std::numeric_limits<double>::digits / 2, iterations);
    if (f < cost) {
      x = refined;
      cost = f;
    }
    if (cost < best_cost) {
      best_cost = cost;
      best_u = x;
    }
  }
  (*u)[d] = best_u;
  return best_cost;
}

// Brent's method on the one non-linear parameter: a scan, then every local minimum.
void MinimizeOne(Projection* projection, double lower, double upper,
                 const SeparableIdentifier::Options& options) {
  std::vector<double> u = {lower};
  MinimizeAlong(projection, &u, 0, lower, upper, options.scan_points, options);
  projection->Profile(u.data());
}

double BobyqaProfile(unsigned, const double* u, double*, void* data) {
  return static_cast<Projection*>(data)->Profile(u);
}

// Line searches of the coordinate stage: points per scan, sweeps at most, and the grid
// values to an axis below which they run (three or more parameters at 256 points).
constexpr int kLinePoints = 32;
constexpr int kSweeps = 4;
constexpr int kCoarseAxis = 8;

// A grid over several non-linear parameters; then, where it has fewer than kCoarseAxis
// values to an axis, from its best point each parameter in turn searched across its whole
// box (MinimizeAlong) with the others held, sweep after sweep until one lowers J_e by less
// than a relative 1e-12; then BOBYQA from the best grid points (and that point). The line
// searches find the basin where the parameters are nearly independent (each branch's
// Stribeck speed beside a ripple period shared by both, which couples the branches into
// one problem of three) though the grid's cells straddle it.
void MinimizeSeveral(Projection* projection, const std::vector<double>& lower,
                     const std::vector<double>& upper,
                     const SeparableIdentifier::Options& options) {
  const int dims = static_cast<int>(lower.size());
  const int per_axis = std::max(
      3, static_cast<int>(std::floor(std::pow(options.scan_points, 1.0 / dims) + 1e-9)));
  std::vector<std::pair<double, std::vector<double>>> grid;
  std::vector<int> index(dims, 0);
  std::vector<double> u(dims);
  while (true) {
    for (int d = 0; d < dims; ++d) {
      u[d] = lower[d] + (upper[d] - lower[d]) * (index[d] + 0.5) / per_axis;
    }
    grid.emplace_back(projection->Profile(u.data()), u);
    int d = 0;
    while (d < dims && ++index[d] == per_axis) index[d++] = 0;
    if (d == dims) break;
  }
  const int starts = std::min<int>(options.polish_starts, static_cast<int>(grid.size()));
  std::partial_sort(grid.begin(), grid.begin() + starts, grid.end(),
                    [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<double> line = grid.front().second;
  double line_cost = grid.front().first;
  for (int sweep = 0; per_axis < kCoarseAxis && sweep < kSweeps; ++sweep) {
    const double before = line_cost;
    for (int d = 0; d < dims; ++d) {
      const double held = line[d];
      const double cost = MinimizeAlong(projection, &line, d, lower[d], upper[d], kLinePoints, options);
      if (cost < line_cost) {
        line_cost = cost;
      } else {
        line[d] = held;  // the scan's values missed the one it started from
      }
    }
    if (!(line_cost < before * (1.0 - 1e-12))) break;
  }
  const bool searched = line != grid.front().second;
  if (searched) grid.insert(grid.begin(), {line_cost, line});
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<double> best;
  for (int s = 0; s < starts + searched; ++s) {
    std::vector<double> x = grid[s].second;
    nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(dims));
    nlopt_set_lower_bounds(opt, lower.data());
    nlopt_set_upper_bounds(opt, upper.data());
    nlopt_set_min_objective(opt, &BobyqaProfile, projection);
    nlopt_set_xtol_rel(opt, 1e-10);
    nlopt_set_ftol_rel(opt, 1e-15);
    nlopt_set_maxeval(opt, 2000);
    double cost = grid[s].first;
    nlopt_optimize(opt, x.data(), &cost);
    nlopt_destroy(opt);
    if (cost < best_cost) {
      best_cost = cost;
      best = x;
    }
  }
  projection->Profile(best.data());
}

}  // namespace

std::string SeparableInapplicability(const FrictionModel& model) {
  if (model.IsDynamic()) {
    return "separable does not apply to the lugre model: its bristle state depends on every "
           "parameter, so none enters linearly; use ga+ceres";
  }
  return {};
}

SeparableIdentifier::SeparableIdentifier(Options options) : options_(options) {
  if (options_.scan_points < 3) {
    throw std::invalid_argument("separable scan_points must be >= 3, while a value of " +
                                std::to_string(options_.scan_points) + " was detected");
  }
  if (options_.brent_iterations < 1) {
    throw std::invalid_argument("separable brent_iterations must be >= 1, while a value of " +
                                std::to_string(options_.brent_iterations) + " was detected");
  }
  if (options_.polish_starts < 1) {
    throw std::invalid_argument("separable polish_starts must be >= 1, while a value of " +
                                std::to_string(options_.polish_starts) + " was detected");
  }
}

Fit SeparableIdentifier::Identify(const IdentifyProblem& problem) const {
  const std::string reason = SeparableInapplicability(problem.model);
  if (!reason.empty()) throw std::invalid_argument(reason);
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  const auto started = std::chrono::steady_clock::now();
  const ModelData& data = *problem.data;
  const std::vector<bool> log_scaled = layout.LogScaled();
  const std::vector<double> lower_search = ToSearchCoordinates(problem.bounds.lower, log_scaled);
  const std::vector<double> upper_search = ToSearchCoordinates(problem.bounds.upper, log_scaled);
  std::vector<double> params = layout.InitialPoint(problem.bounds);
  const std::vector<bool> fitted = FittedParameters(layout, data);

  // The branches apart when nothing is shared, else one problem over every row.
  std::vector<std::vector<ParameterGroup>> parts;
  if (layout.HasShared()) {
    parts.push_back({ParameterGroup::kPositive, ParameterGroup::kNegative, ParameterGroup::kShared});
  } else {
    parts.push_back({ParameterGroup::kPositive});
    parts.push_back({ParameterGroup::kNegative});
  }
  std::int64_t evaluations = 0;
  for (const auto& groups : parts) {
    Projection projection;
    projection.model = &problem.model;
    projection.data = &data;
    for (std::size_t i = 0; i < data.size(); ++i) {
      const ParameterGroup branch =
          data.samples[i].speed > 0.0 ? ParameterGroup::kPositive : ParameterGroup::kNegative;
      if (std::find(groups.begin(), groups.end(), branch) != groups.end()) {
        projection.rows.push_back(i);
      }
    }
    if (projection.rows.empty()) continue;
    std::vector<double> lower, upper, linear_lower, linear_upper;
    for (int i = 0; i < layout.size(); ++i) {
      if (!fitted[i] ||
          std::find(groups.begin(), groups.end(), layout[i].group) == groups.end()) {
        continue;
      }
      if (layout[i].linear) {
        projection.linear.push_back(i);
        linear_lower.push_back(problem.bounds.lower[i]);
        linear_upper.push_back(problem.bounds.upper[i]);
      } else {
        projection.nonlinear.push_back(i);
        projection.log_scale.push_back(layout[i].scale == SearchScale::kLog);
        lower.push_back(lower_search[i]);
        upper.push_back(upper_search[i]);
      }
    }
    projection.lower = Eigen::Map<Eigen::VectorXd>(linear_lower.data(), linear_lower.size());
    projection.upper = Eigen::Map<Eigen::VectorXd>(linear_upper.data(), linear_upper.size());
    projection.point = params;
    if (projection.nonlinear.empty()) {
      projection.Profile(nullptr);
    } else if (projection.nonlinear.size() == 1) {
      MinimizeOne(&projection, lower[0], upper[0], options_);
    } else {
      MinimizeSeveral(&projection, lower, upper, options_);
    }
    for (int i : projection.linear) params[i] = projection.point[i];
    for (int i : projection.nonlinear) params[i] = projection.point[i];
    evaluations += projection.evaluations;
  }

  Fit fit = ScoredFit(problem, Name(), std::move(params));
  FitStage stage;
  stage.method = Name();
  stage.termination = "EXACT";
  stage.message = "bounded linear least squares of the linear parameters inside a global "
                  "search of the non-linear ones (" +
                  std::to_string(options_.scan_points) + "-point scan, then Brent or BOBYQA)";
  stage.evaluations = evaluations;
  stage.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
