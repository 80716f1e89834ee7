#pragma once

#include <vector>

#include <Eigen/Core>

#include "frictune/friction/friction_model.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// Where a static model's effect parameters start in its parameter vector, -1 when the
// model has not the effect: what the vectorised cost reads instead of walking the
// model's effect list at every row.
struct StaticEffectOffsets {
  StaticEffectOffsets() = default;
  explicit StaticEffectOffsets(const FrictionModel& model);
  int exponent = -1, quadratic = -1, ripple = -1, temperature = -1, load = -1, inertia = -1;
  int harmonics = 0;  // of the ripple
};

// The rows of one speed branch (v > 0 or v < 0) as contiguous arrays with the branch's
// direction folded in, so that every row of a static friction model evaluates as
//   sgn(v) torque - [g(|v|) + sigma |v| + cq v^2 + sgn(v) (ripple(x) + J a)],
// which is sgn(v) times eq. (28)'s residual, with g the Stribeck magnitude of eq. (25)
// as the effects change it. Held apart as arrays, the exponentials vectorise: this is the
// fast path of ModelObjective, pinned to FrictionModel::Torque by a test. The arrays are
// padded with zero-weight rows to whole SIMD packets, so Eigen never falls back to the
// scalar exp for a remainder.
class VectorisedBranch {
 public:
  VectorisedBranch() = default;
  // The rows of `data` listed in `rows`, all of whose speeds have the sign of `branch`
  // (0 positive, 1 negative), with the signals the effects of `model` read.
  VectorisedBranch(int branch, const std::vector<std::size_t>& rows, const ModelData& data,
                   const FrictionModel& model);

  // 1/2 sum of squared residuals of the base model at the branch's [Fc, Fs, vs, sigma] =
  // p[0..3], eqs. (28)-(29).
  double BaseCost(const double* p) const;
  // The same for a static model with effects at its whole parameter vector p.
  double StaticCost(const StaticEffectOffsets& at, const double* p) const;

  Eigen::Index rows() const { return rows_; }

 private:
  int branch_ = 0;
  double direction_ = 1.0;
  Eigen::Index rows_ = 0;
  Eigen::ArrayXd speed_, speed_squared_, torque_, weight_;  // |v|, v^2, sgn(v) torque, 1
  // Filled only when an effect reads them: ln |v| (exponent), T - T0 (temperature), the
  // payload (load), 2 pi x (ripple) and sgn(v) a (inertia).
  Eigen::ArrayXd log_speed_, temperature_excess_, load_, angle_, acceleration_;
};

}  // namespace frictune
