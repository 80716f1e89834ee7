#pragma once

#include <limits>
#include <string>
#include <vector>

#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// How sure one fitted parameter is: its standard error and 95 % interval from the
// linearised least-squares covariance at the optimum, or, when that would mislead, the
// reason in words.
struct ParameterUncertainty {
  bool well_identified = false;
  double standard_error = std::numeric_limits<double>::quiet_NaN();  // unit of the parameter
  double lower = std::numeric_limits<double>::quiet_NaN();           // 95 % interval
  double upper = std::numeric_limits<double>::quiet_NaN();
  std::string reason;  // why the parameter is poorly identified; empty when well identified
  // A caveat on a well-identified parameter's interval, empty when there is none: an
  // interval that reaches past a bound of the search box which is not a physical limit
  // (the data allow values the box excludes).
  std::string note;
};

struct FitUncertainty {
  // s^2 = 2 J_e / (N - r), r the rank of the free parameters' Jacobian (the directions
  // among them that the data see): the noise variance of e_I [N^2*m^2].
  double residual_variance = 0.0;
  int degrees_of_freedom = 0;  // N - r
  double t_quantile = 0.0;     // Student t, 97.5 % quantile at N - r degrees of freedom
  std::vector<ParameterUncertainty> parameters;  // in the model's layout order
};

// Uncertainty of `params`, a least-squares optimum of J_e (eq. 29) of `model` on `data`
// inside `bounds`. The covariance is s^2 (J^T J)^-1 over the free parameters, J the
// Jacobian of e_I (eq. 28) by automatic differentiation of FrictionModel::Torque. A
// parameter is flagged poorly identified, with the reason, when
//   - its branch has no data (it is not fitted at all);
//   - the signal it needs does not vary in the data (a temperature coefficient on data
//     at one temperature, a load coefficient at one payload);
//   - it sits on a bound of the box (the optimum is constrained there; it is then held
//     fixed and the others' covariance is conditional on it);
//   - its branch has no more distinct speeds than free parameters (an exact fit that no
//     sample checks);
//   - the residuals' derivative by it is not finite at `params`;
//   - J^T J, its columns scaled to unit norm so that the judgement does not depend on
//     the parameters' units, is rank deficient (reciprocal condition number below
//     1e-14): the parameters along the direction the data do not see are named, held
//     fixed, and the others' covariance is computed again without them;
//   - its 95 % interval is wider than the value itself, for a parameter whose true size
//     cannot be zero (an effect's coefficient may well be zero: it is judged by its
//     interval alone).
// The interval is value +- t * standard error. A well-identified parameter whose interval
// reaches past a bound of the box, where that bound is a choice of the search and not the
// parameter's physical minimum, gets a note saying so. The linearisation assumes Gaussian noise
// of equal variance on every row and a model that fits.
FitUncertainty EstimateUncertainty(const FrictionModel& model, const ModelData& data,
                                   const std::vector<double>& params,
                                   const ParameterBounds& bounds);

}  // namespace frictune
