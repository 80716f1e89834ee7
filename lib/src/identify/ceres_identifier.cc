#include "frictune/identify/ceres_identifier.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "frictune/identify/initial_guess.h"
#include "frictune/validation.h"
#include "model_residual.h"

namespace frictune {
namespace {

std::unique_ptr<ceres::LossFunction> MakeLoss(CeresIdentifier::Loss loss, double scale) {
  switch (loss) {
    case CeresIdentifier::Loss::kNone:
      return nullptr;
    case CeresIdentifier::Loss::kHuber:
      return std::make_unique<ceres::HuberLoss>(scale);
    case CeresIdentifier::Loss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(scale);
  }
  return nullptr;
}

}  // namespace

CeresIdentifier::CeresIdentifier(Options options) : options_(options) {
  if (options_.max_iterations < 1) {
    throw std::invalid_argument("ceres max_iterations must be >= 1, while a value of " +
                                std::to_string(options_.max_iterations) + " was detected");
  }
  RequireAbove("ceres function_tolerance", options_.function_tolerance, 0.0);
  RequireAbove("ceres gradient_tolerance", options_.gradient_tolerance, 0.0);
  RequireAbove("ceres parameter_tolerance", options_.parameter_tolerance, 0.0);
  RequireAtLeast("ceres loss_scale (0 = 1 % of max |torque|)", options_.loss_scale, 0.0);
}

Fit CeresIdentifier::Identify(const IdentifyProblem& problem) const {
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  const ModelData& data = *problem.data;
  std::vector<double> params =
      problem.start ? ClampToBounds(*problem.start, problem.bounds)
                    : DataDerivedGuess(problem.model, data, problem.bounds);
  double max_torque = 0.0;
  for (double t : data.torque) max_torque = std::max(max_torque, std::abs(t));
  const double scale = options_.loss_scale > 0.0 ? options_.loss_scale : 0.01 * max_torque;
  const std::unique_ptr<ceres::LossFunction> loss = MakeLoss(options_.loss, scale);
  if (loss && problem.model.IsDynamic()) {
    throw std::invalid_argument("a robust loss weighs rows one by one, but the lugre model's "
                                "rows share one state along the log: use --loss none");
  }

  ceres::Problem ceres_problem(internal::ModelProblemOptions());
  internal::AddModelResiduals(&problem.model, &data, params.data(), loss.get(), &ceres_problem);
  for (int i = 0; i < layout.size(); ++i) {
    ceres_problem.SetParameterLowerBound(params.data(), i, problem.bounds.lower[i]);
    ceres_problem.SetParameterUpperBound(params.data(), i, problem.bounds.upper[i]);
  }
  // The parameters of a branch without data stay where they are.
  const std::vector<bool> fitted = FittedParameters(layout, data);
  std::vector<int> held;
  for (int i = 0; i < layout.size(); ++i) {
    if (!fitted[i]) held.push_back(i);
  }
  if (!held.empty()) {
    ceres_problem.SetManifold(params.data(), new ceres::SubsetManifold(layout.size(), held));
  }

  ceres::Solver::Options solver;
  solver.trust_region_strategy_type = options_.trust_region == TrustRegion::kDogleg
                                          ? ceres::DOGLEG
                                          : ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options_.max_iterations;
  solver.function_tolerance = options_.function_tolerance;
  solver.gradient_tolerance = options_.gradient_tolerance;
  solver.parameter_tolerance = options_.parameter_tolerance;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &ceres_problem, &summary);

  FitStage stage;
  stage.method = Name();
  stage.termination = ceres::TerminationTypeToString(summary.termination_type);
  stage.message = summary.message;
  stage.iterations = static_cast<int>(summary.iterations.size()) - 1;
  stage.evaluations = summary.num_residual_evaluations + summary.num_jacobian_evaluations;
  stage.seconds = summary.total_time_in_seconds;
  if (loss) {
    std::ostringstream objective;
    objective << LossName(options_.loss) << '(' << scale << ')';
    stage.objective = objective.str();
  }
  stage.initial_cost = summary.initial_cost;
  stage.final_cost = summary.final_cost;

  Fit fit = ScoredFit(problem, Name(), std::move(params));
  if (!loss) {
    for (const auto& iteration : summary.iterations) {
      if (iteration.step_is_successful) fit.cost_history.push_back(iteration.cost);
    }
  }
  if (summary.termination_type == ceres::FAILURE || summary.termination_type == ceres::USER_FAILURE) {
    fit.notes.push_back("ceres failed: " + summary.message);
  }
  RecordStage(stage, &fit);
  return fit;
}

CeresIdentifier::Loss ParseLoss(const std::string& name) {
  if (name == "none") return CeresIdentifier::Loss::kNone;
  if (name == "huber") return CeresIdentifier::Loss::kHuber;
  if (name == "cauchy") return CeresIdentifier::Loss::kCauchy;
  throw std::invalid_argument("unknown loss '" + name + "' (expected none, huber or cauchy)");
}

std::string LossName(CeresIdentifier::Loss loss) {
  switch (loss) {
    case CeresIdentifier::Loss::kNone:
      return "none";
    case CeresIdentifier::Loss::kHuber:
      return "huber";
    case CeresIdentifier::Loss::kCauchy:
      return "cauchy";
  }
  return "none";
}

CeresIdentifier::TrustRegion ParseTrustRegion(const std::string& name) {
  if (name == "levenberg-marquardt") return CeresIdentifier::TrustRegion::kLevenbergMarquardt;
  if (name == "dogleg") return CeresIdentifier::TrustRegion::kDogleg;
  throw std::invalid_argument("unknown trust region '" + name +
                              "' (expected levenberg-marquardt or dogleg)");
}

std::string TrustRegionName(CeresIdentifier::TrustRegion strategy) {
  return strategy == CeresIdentifier::TrustRegion::kDogleg ? "dogleg" : "levenberg-marquardt";
}

}  // namespace frictune
