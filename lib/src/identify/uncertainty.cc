#include "frictune/identify/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include <Eigen/SVD>
#include <boost/math/distributions/students_t.hpp>

#include "frictune/identify/objective.h"
#include "frictune/identify/stribeck_derivatives.h"
#include "stribeck_residual.h"

namespace frictune {
namespace {

// J^T J is rank deficient below this reciprocal condition number (Ceres' default for
// DENSE_SVD covariance).
constexpr double kMinReciprocalCondition = 1e-14;
// A parameter takes part in a null direction when its share of the unit vector exceeds this.
constexpr double kNullDirectionShare = 0.1;
// A parameter this close to a bound, relative to the box width, is on it.
constexpr double kOnBoundTolerance = 1e-7;

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::size_t DistinctSpeeds(const Measurements& data, int offset) {
  std::set<double> speeds;
  for (double v : data.speed) {
    if ((offset == 0) == (v > 0.0)) speeds.insert(v);
  }
  return speeds.size();
}

// Why parameter i, on a bound, has no interval; empty when it is inside the box.
std::string BoundReason(const StribeckParameters& params, const StribeckBounds& bounds, int i) {
  const double tolerance = kOnBoundTolerance * (bounds.upper[i] - bounds.lower[i]);
  const char* side = nullptr;
  double value = 0.0;
  if (params[i] - bounds.lower[i] <= tolerance) {
    side = "lower";
    value = bounds.lower[i];
  } else if (bounds.upper[i] - params[i] <= tolerance) {
    side = "upper";
    value = bounds.upper[i];
  } else {
    return {};
  }
  return std::string("on its ") + side + " bound " + Format("%.6g", value) +
         ": the optimum presses against the search box, so the linearised interval does "
         "not apply (it is held fixed for the other parameters' covariance)";
}

// When the free columns of the branch's Jacobian are (numerically) dependent, the reason
// naming the parameters along the direction the data do not see; empty otherwise.
// Checked before Ceres' covariance, which would only log and fail.
std::string RankDeficiency(const Eigen::MatrixXd& jacobian, int offset,
                           const std::vector<int>& free) {
  Eigen::MatrixXd columns(jacobian.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t c = 0; c < free.size(); ++c) columns.col(c) = jacobian.col(offset + free[c]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(columns, Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double ratio = sigma[sigma.size() - 1] / sigma[0];
  if (sigma[0] > 0.0 && ratio * ratio >= kMinReciprocalCondition) return {};
  const Eigen::VectorXd direction = svd.matrixV().col(sigma.size() - 1);
  std::vector<std::string> names;
  for (std::size_t c = 0; c < free.size(); ++c) {
    if (std::abs(direction[c]) > kNullDirectionShare) {
      names.push_back(StribeckParameters::Names()[offset + free[c]]);
    }
  }
  std::string what = "the data do not constrain " + names[0];
  if (names.size() > 1) {
    what = "the data cannot tell " + names[0];
    for (std::size_t k = 1; k < names.size(); ++k) {
      what += (k + 1 == names.size() ? " and " : ", ") + names[k];
    }
    what += " apart";
  }
  return "rank deficient: " + what + " (reciprocal condition number of J^T J " +
         Format("%.2g", ratio * ratio) + ", below 1e-14)";
}

}  // namespace

FitUncertainty EstimateUncertainty(const Measurements& data, const StribeckParameters& params,
                                   const StribeckBounds& bounds) {
  FitUncertainty result;
  const StribeckObjective objective(data);
  const bool has_branch[2] = {objective.HasPositive(), objective.HasNegative()};

  // Which parameters are free, and why the others are not.
  std::vector<int> free_count(2, 0);
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    ParameterUncertainty& u = result.parameters[i];
    if (!has_branch[i / 4]) {
      u.reason = "no data in its branch, so it is not fitted";
      continue;
    }
    u.reason = BoundReason(params, bounds, i);
    if (u.reason.empty()) ++free_count[i / 4];
  }
  const int free_total = free_count[0] + free_count[1];
  result.degrees_of_freedom = static_cast<int>(data.size()) - free_total;
  const double cost = objective.Cost(params.data());

  if (result.degrees_of_freedom <= 0) {
    for (auto& u : result.parameters) {
      if (u.reason.empty()) {
        u.reason = "no degrees of freedom left to estimate the noise (N = " +
                   std::to_string(data.size()) + " rows for " + std::to_string(free_total) +
                   " free parameters)";
      }
    }
    return result;
  }
  result.residual_variance = 2.0 * cost / result.degrees_of_freedom;
  const boost::math::students_t student(result.degrees_of_freedom);
  result.t_quantile = boost::math::quantile(boost::math::complement(student, 0.025));

  const Eigen::MatrixXd jacobian = StribeckDerivatives(data).ResidualJacobian(params.data());
  StribeckParameters x = params;
  ceres::Problem problem(internal::StribeckProblemOptions());
  internal::AddStribeckResiduals(data, x.data(), nullptr, &problem);
  for (int branch = 0; branch < 2; ++branch) {
    if (!has_branch[branch] || free_count[branch] == 0) continue;
    const int offset = 4 * branch;
    const char* name = branch == 0 ? "positive" : "negative";
    double* block = x.data() + offset;
    const std::size_t speeds = DistinctSpeeds(data, offset);
    if (speeds <= static_cast<std::size_t>(free_count[branch])) {
      for (int k = 0; k < 4; ++k) {
        ParameterUncertainty& u = result.parameters[offset + k];
        if (u.reason.empty()) {
          u.reason = "the " + std::string(name) + " branch has only " + std::to_string(speeds) +
                     " distinct speeds for its " + std::to_string(free_count[branch]) +
                     " free parameters: they fit those speeds exactly and no sample checks "
                     "them";
        }
      }
      continue;
    }
    // The branches share no parameter, so each one's covariance is computed alone, with
    // the other branch held fixed and this branch's on-bound parameters held too.
    double* other = x.data() + (4 - offset);
    if (problem.HasParameterBlock(other)) problem.SetParameterBlockConstant(other);
    problem.SetParameterBlockVariable(block);
    std::vector<int> fixed, free;
    for (int k = 0; k < 4; ++k) {
      (result.parameters[offset + k].reason.empty() ? free : fixed).push_back(k);
    }
    const std::string deficiency = RankDeficiency(jacobian, offset, free);
    if (!deficiency.empty()) {
      for (int k : free) result.parameters[offset + k].reason = deficiency;
      continue;
    }
    if (!fixed.empty()) problem.SetManifold(block, new ceres::SubsetManifold(4, fixed));

    ceres::Covariance::Options options;
    options.algorithm_type = ceres::DENSE_SVD;
    options.min_reciprocal_condition_number = kMinReciprocalCondition;
    options.num_threads = 1;
    ceres::Covariance covariance(options);
    // In the tangent space: the free parameters only, in their order.
    double matrix[16];
    const std::vector<std::pair<const double*, const double*>> wanted = {{block, block}};
    const bool computed = covariance.Compute(wanted, &problem) &&
                          covariance.GetCovarianceBlockInTangentSpace(block, block, matrix);
    for (int k = 0; k < 4; ++k) {
      ParameterUncertainty& u = result.parameters[offset + k];
      if (!u.reason.empty()) continue;
      if (!computed) {
        u.reason = "Ceres could not compute the covariance of the " + std::string(name) +
                   " branch";
        continue;
      }
      const int i = offset + k;
      const int f = static_cast<int>(std::find(free.begin(), free.end(), k) - free.begin());
      const int n = static_cast<int>(free.size());
      u.standard_error = std::sqrt(result.residual_variance * matrix[f * n + f]);
      const double half_width = result.t_quantile * u.standard_error;
      if (!std::isfinite(half_width) || 2.0 * half_width > std::abs(params[i])) {
        u.reason = "its 95 % interval (+-" + Format("%.3g", half_width) +
                   ") is wider than the value " + Format("%.6g", params[i]) +
                   " itself: the data barely constrain it";
        continue;
      }
      u.well_identified = true;
      u.lower = params[i] - half_width;
      u.upper = params[i] + half_width;
    }
  }
  return result;
}

}  // namespace frictune
