#include "frictune/identify/uncertainty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include <Eigen/SVD>
#include <boost/math/distributions/students_t.hpp>

#include "frictune/identify/identifier.h"
#include "frictune/identify/model_derivatives.h"
#include "frictune/identify/objective.h"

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

std::size_t DistinctSpeeds(const ModelData& data, int branch) {
  std::set<double> speeds;
  for (const FrictionSample& sample : data.samples) {
    if ((branch == 0) == (sample.speed > 0.0)) speeds.insert(sample.speed);
  }
  return speeds.size();
}

// The distinct values of a signal, up to two: enough to say whether it varies.
std::set<double> TwoValuesOf(const ModelData& data, const std::string& signal) {
  std::set<double> values;
  for (const FrictionSample& s : data.samples) {
    const double value = signal == "temperature"    ? s.temperature
                         : signal == "load"         ? s.load
                         : signal == "position"     ? s.position
                         : signal == "acceleration" ? s.acceleration
                                                    : s.time;
    values.insert(value);
    if (values.size() > 1) break;
  }
  return values;
}

// Why parameter i, on a bound, has no interval; empty when it is inside the box.
std::string BoundReason(const std::vector<double>& params, const ParameterBounds& bounds, int i) {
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

// `free`'s Jacobian columns scaled to unit norm, and the scales (1 for a column of
// zeros): whether J^T J is rank deficient, and along which direction, then does not depend
// on the parameters' units (a Coulomb level in N*m beside a drag coefficient in
// N*m*s^2/rad^2), and the covariance is the same: (J^T J)^-1 = D^-1 (J_s^T J_s)^-1 D^-1
// with J_s = J D^-1.
Eigen::MatrixXd ScaledColumns(const Eigen::MatrixXd& jacobian, const std::vector<int>& free,
                              Eigen::VectorXd* scales) {
  Eigen::MatrixXd columns(jacobian.rows(), static_cast<Eigen::Index>(free.size()));
  scales->resize(static_cast<Eigen::Index>(free.size()));
  for (std::size_t c = 0; c < free.size(); ++c) {
    const double norm = jacobian.col(free[c]).norm();
    (*scales)[c] = norm > 0.0 ? 1.0 / norm : 1.0;
    columns.col(c) = jacobian.col(free[c]) * (*scales)[c];
  }
  return columns;
}

// Whether the data see the direction of singular value `sigma` of the scaled columns whose
// largest is `largest`: its squared ratio to the largest, the reciprocal condition number
// of J_s^T J_s along it, reaches kMinReciprocalCondition.
bool IsSeen(double sigma, double largest) {
  if (!(largest > 0.0)) return false;
  const double ratio = sigma / largest;
  return ratio * ratio >= kMinReciprocalCondition;
}

// The numerical rank of scaled columns of singular values `sigma`: the directions the
// data see.
int SeenDirections(const Eigen::VectorXd& sigma) {
  int rank = 0;
  for (Eigen::Index k = 0; k < sigma.size(); ++k) rank += IsSeen(sigma[k], sigma[0]);
  return rank;
}

// The note of a well-identified parameter whose interval reaches past a bound of the box
// that is not its physical minimum; empty otherwise.
std::string BoxNote(const ParameterUncertainty& u, const ParameterSpec& spec,
                    const ParameterBounds& bounds, int i) {
  const char* side = nullptr;
  double value = 0.0;
  if (u.upper > bounds.upper[i]) {
    side = "upper";
    value = bounds.upper[i];
  } else if (u.lower < bounds.lower[i] && bounds.lower[i] > spec.minimum) {
    side = "lower";
    value = bounds.lower[i];
  } else {
    return {};
  }
  return std::string("its 95 % interval reaches past the search box's ") + side + " bound " +
         Format("%.6g", value) + ": the data allow values the box excludes, so widen its "
         "bounds if such values are physical";
}

// The parameters along the direction of the free Jacobian columns the data do not see,
// and the reason in words; no parameters when the columns are independent.
struct RankDeficiency {
  std::vector<int> parameters;
  std::string reason;
};

RankDeficiency RankDeficiencyOf(const Eigen::JacobiSVD<Eigen::MatrixXd>& svd,
                                const ParameterLayout& layout, const std::vector<int>& free) {
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (IsSeen(sigma[sigma.size() - 1], sigma[0])) return {};
  const double ratio = sigma[0] > 0.0 ? sigma[sigma.size() - 1] / sigma[0] : 0.0;
  // A unit vector of at most 64 components has one above kNullDirectionShare (the
  // columns are finite, so the vector is).
  const Eigen::VectorXd direction = svd.matrixV().col(sigma.size() - 1);
  RankDeficiency deficiency;
  std::vector<std::string> names;
  for (std::size_t c = 0; c < free.size(); ++c) {
    if (std::abs(direction[c]) > kNullDirectionShare) {
      deficiency.parameters.push_back(free[c]);
      names.push_back(layout[free[c]].name);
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
  deficiency.reason = "rank deficient: " + what + " (reciprocal condition number of J^T J, " +
                      "columns scaled to unit norm, " + Format("%.2g", ratio * ratio) +
                      ", below " + Format("%g", kMinReciprocalCondition) +
                      "; held fixed for the other parameters' covariance)";
  return deficiency;
}

// Parameters that cannot be zero are judged against their value too; an effect's
// coefficient, which may well be zero, by its interval alone.
bool CannotBeZero(const ParameterSpec& spec, int i) {
  return i < StribeckParameters::kSize || (spec.minimum >= 0.0 && !spec.may_be_zero);
}

}  // namespace

FitUncertainty EstimateUncertainty(const FrictionModel& model, const ModelData& data,
                                   const std::vector<double>& params,
                                   const ParameterBounds& bounds) {
  const ParameterLayout layout = model.Layout(DataScale{});
  const int p = layout.size();
  FitUncertainty result;
  result.parameters.resize(p);
  const std::vector<bool> fitted = FittedParameters(layout, data);

  // Which parameters are free, and why the others are not.
  for (int i = 0; i < p; ++i) {
    ParameterUncertainty& u = result.parameters[i];
    const ParameterSpec& spec = layout[i];
    if (!fitted[i]) {
      u.reason = "no data in its branch, so it is not fitted";
      continue;
    }
    if (!spec.needs_variation_of.empty() && TwoValuesOf(data, spec.needs_variation_of).size() < 2) {
      u.reason = "the data hold a single " + spec.needs_variation_of + " (" +
                 Format("%.6g", *TwoValuesOf(data, spec.needs_variation_of).begin()) +
                 "), so its effect cannot be told from the base model's parameters";
      continue;
    }
    u.reason = BoundReason(params, bounds, i);
  }
  std::vector<int> free;
  for (int i = 0; i < p; ++i) {
    if (result.parameters[i].reason.empty()) free.push_back(i);
  }
  const ModelObjective objective(model, data);
  const double cost = objective.Cost(params.data());
  const Eigen::MatrixXd jacobian = ModelDerivatives(model, data).ResidualJacobian(params.data());

  // A branch with no more distinct speeds than free parameters fits them exactly.
  for (int branch = 0; branch < 2; ++branch) {
    const ParameterGroup group = branch == 0 ? ParameterGroup::kPositive : ParameterGroup::kNegative;
    int count = 0;
    for (int i : free) count += layout[i].group == group;
    const std::size_t speeds = DistinctSpeeds(data, branch);
    if (count == 0 || speeds > static_cast<std::size_t>(count)) continue;
    for (int i : free) {
      if (layout[i].group != group) continue;
      result.parameters[i].reason =
          "the " + std::string(branch == 0 ? "positive" : "negative") + " branch has only " +
          std::to_string(speeds) + " distinct speeds for its " + std::to_string(count) +
          " free parameters: they fit those speeds exactly and no sample checks them";
    }
  }
  for (int i : free) {
    if (!jacobian.col(i).allFinite()) {
      result.parameters[i].reason =
          "the residuals' derivative by it is not finite at these parameters, so the "
          "linearised interval does not exist";
    }
  }

  // The free parameters use up as many degrees of freedom as the data see independent
  // directions among them: N - rank(J), a parameter whose derivative is not finite
  // counted as one. The decomposition of the finite columns serves the rank test below
  // too when nothing else is flagged.
  std::vector<int> finite;
  for (int i : free) {
    if (jacobian.col(i).allFinite()) finite.push_back(i);
  }
  Eigen::VectorXd scales;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd;
  if (!finite.empty()) svd.compute(ScaledColumns(jacobian, finite, &scales), Eigen::ComputeThinV);
  const int rank = static_cast<int>(free.size() - finite.size()) +
                   (finite.empty() ? 0 : SeenDirections(svd.singularValues()));
  result.degrees_of_freedom = static_cast<int>(data.size()) - rank;
  // Drops the parameters flagged so far from `free`.
  auto drop_flagged = [&result](std::vector<int>* indices) {
    indices->erase(std::remove_if(indices->begin(), indices->end(),
                                  [&](int i) { return !result.parameters[i].reason.empty(); }),
                   indices->end());
  };
  if (result.degrees_of_freedom <= 0) {
    for (int i : free) {
      if (result.parameters[i].reason.empty()) {
        result.parameters[i].reason =
            "no degrees of freedom left to estimate the noise (N = " +
            std::to_string(data.size()) + " rows for " + std::to_string(rank) +
            " independent free parameters)";
      }
    }
    return result;
  }
  result.residual_variance = 2.0 * cost / result.degrees_of_freedom;
  const boost::math::students_t student(result.degrees_of_freedom);
  result.t_quantile = boost::math::quantile(boost::math::complement(student, 0.025));
  drop_flagged(&free);
  // A rank-deficient J^T J flags the parameters along the direction the data do not see,
  // holds them fixed, and tries the others again.
  for (bool decomposed = free == finite; !free.empty(); decomposed = false) {
    if (!decomposed) svd.compute(ScaledColumns(jacobian, free, &scales), Eigen::ComputeThinV);
    const RankDeficiency deficiency = RankDeficiencyOf(svd, layout, free);
    if (!deficiency.parameters.empty()) {
      for (int i : deficiency.parameters) result.parameters[i].reason = deficiency.reason;
      drop_flagged(&free);
      continue;
    }
    // (J_s^T J_s)^-1 = V S^-2 V^T over the free parameters.
    const Eigen::MatrixXd& V = svd.matrixV();
    const Eigen::VectorXd inverse_squares = svd.singularValues().array().square().inverse();
    for (std::size_t c = 0; c < free.size(); ++c) {
      const int i = free[c];
      ParameterUncertainty& u = result.parameters[i];
      const double variance = scales[c] * scales[c] *
          (V.row(c).array().square() * inverse_squares.transpose().array()).sum();
      u.standard_error = std::sqrt(result.residual_variance * variance);
      const double half_width = result.t_quantile * u.standard_error;
      if (!std::isfinite(half_width) ||
          (CannotBeZero(layout[i], i) && 2.0 * half_width > std::abs(params[i]))) {
        u.reason = "its 95 % interval (+-" + Format("%.3g", half_width) +
                   ") is wider than the value " + Format("%.6g", params[i]) +
                   " itself: the data barely constrain it";
        continue;
      }
      u.well_identified = true;
      u.lower = params[i] - half_width;
      u.upper = params[i] + half_width;
      u.note = BoxNote(u, layout[i], bounds, i);
    }
    break;
  }
  return result;
}

}  // namespace frictune
