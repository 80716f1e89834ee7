#include "frictune/identify/genetic_identifier.h"

#include <cmath>

#include "frictune/identify/objective.h"

namespace frictune {

Fit GeneticIdentifier::Identify(const IdentifyProblem& problem) const {
  problem.bounds.Validate();
  const StribeckObjective objective(*problem.data);
  BoxProblem box;
  box.lower.assign(problem.bounds.lower.values.begin(), problem.bounds.lower.values.end());
  box.upper.assign(problem.bounds.upper.values.begin(), problem.bounds.upper.values.end());
  const bool log_speeds = speeds_ == StribeckSpeedGenes::kLogarithmic;
  if (log_speeds) {
    for (int i : {StribeckParameters::kVsPos, StribeckParameters::kVsNeg}) {
      box.lower[i] = std::log(box.lower[i]);
      box.upper[i] = std::log(box.upper[i]);
    }
    box.cost = [&objective](const double* z) { return objective.CostWithLogStribeckSpeeds(z); };
  } else {
    box.cost = [&objective](const double* x) { return objective.Cost(x); };
  }
  // The branches are independent terms of J_e: a child keeps a parent's branch term when
  // it inherits that branch's four genes unchanged.
  box.block_of = {0, 0, 0, 0, 1, 1, 1, 1};
  box.block_cost = [&objective, log_speeds](int branch, const double* z) {
    return log_speeds ? objective.BranchCostWithLogStribeckSpeed(branch, z)
                      : objective.BranchCost(branch, z);
  };

  const MinimizeResult result = algorithm_.Minimize(box);
  Fit fit;
  fit.method = Name();
  std::copy(result.x.begin(), result.x.end(), fit.params.values.begin());
  if (log_speeds) {
    for (int i : {StribeckParameters::kVsPos, StribeckParameters::kVsNeg}) {
      fit.params[i] = std::exp(fit.params[i]);
    }
  }
  fit.bounds = problem.bounds;
  fit.cost_history = result.best_cost_history;
  ScoreFit(*problem.data, &fit);
  FitStage stage;
  stage.method = Name();
  stage.termination = result.termination;
  stage.iterations = result.iterations;
  stage.evaluations = result.evaluations;
  stage.seconds = result.seconds;
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
