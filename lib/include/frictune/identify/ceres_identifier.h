#pragma once

#include <string>

#include "frictune/identify/identifier.h"

namespace frictune {

// Nonlinear least squares with Ceres: minimises 1/2 sum rho(e_I^2), e_I of eq. (28), over
// the search box (bound constraints, not penalties), with the Jacobian by automatic
// differentiation of FrictionModel::Torque (dynamic jets; any model). Without a robust
// loss rho(s) = s and the objective is J_e of eq. (29). The model's parameters are one
// block; those of a branch without data are held and stay unidentified. A robust loss is
// refused for LuGre, whose rows share one state. Starts from the problem's start point, or from
// DataDerivedGuess when there is none. Ceres' summary (termination, message, iterations,
// initial and final cost) becomes the Fit's stage.
class CeresIdentifier : public Identifier {
 public:
  enum class TrustRegion { kLevenbergMarquardt, kDogleg };
  // Huber: rho(s) = s for s <= a^2, 2 a sqrt(s) - a^2 beyond; Cauchy: a^2 log(1 + s/a^2).
  enum class Loss { kNone, kHuber, kCauchy };

  struct Options {
    TrustRegion trust_region = TrustRegion::kLevenbergMarquardt;
    Loss loss = Loss::kNone;
    // a [N*m]: the residual size where the robust loss starts to discount a row; 0 means
    // 1 % of the largest |torque| in the data. Unused without a loss.
    double loss_scale = 0.0;
    int max_iterations = 200;             // >= 1
    // Ceres' convergence tests; tight by default because Ceres is the refinement that
    // should land on the optimum to the last digits.
    double function_tolerance = 1e-15;    // |delta cost| / cost, > 0
    double gradient_tolerance = 1e-15;    // max |projected gradient|, > 0
    double parameter_tolerance = 1e-12;   // |delta x| / (|x| + tol), > 0
  };

  // Throws std::invalid_argument naming the bad setting and its value.
  explicit CeresIdentifier(Options options);
  std::string Name() const override { return "ceres"; }
  Fit Identify(const IdentifyProblem& problem) const override;

  const Options& options() const { return options_; }

 private:
  Options options_;
};

// "none", "huber", "cauchy" and back; "levenberg-marquardt", "dogleg" and back. The
// parsers throw std::invalid_argument listing the valid names.
CeresIdentifier::Loss ParseLoss(const std::string& name);
std::string LossName(CeresIdentifier::Loss loss);
CeresIdentifier::TrustRegion ParseTrustRegion(const std::string& name);
std::string TrustRegionName(CeresIdentifier::TrustRegion strategy);

}  // namespace frictune
