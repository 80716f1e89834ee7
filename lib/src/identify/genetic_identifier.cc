#include "frictune/identify/genetic_identifier.h"

#include <vector>

#include "frictune/identify/objective.h"

namespace frictune {

Fit GeneticIdentifier::Identify(const IdentifyProblem& problem) const {
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  const ModelObjective objective(problem.model, *problem.data);
  BoxProblem box;
  box.lower = problem.bounds.lower;
  box.upper = problem.bounds.upper;
  // The GA searches the layout's scales (ln vs for the Stribeck speeds, which span
  // decades; the value itself elsewhere), or every parameter's value as the paper does.
  if (scales_ == SearchScales::kLayout) box.log_scale = layout.LogScaled();
  box.cost = [&objective](const double* p) { return objective.Cost(p); };
  // With no shared parameter the branches are independent terms of J_e: a child keeps a
  // parent's branch term when it inherits that branch's genes unchanged.
  if (objective.Blocks() > 1) {
    box.block_of = layout.CostBlocks();
    box.block_costs = [&objective](int count, const int* branches, const double* const* p,
                                   double* costs) {
      for (int n = 0; n < count; ++n) costs[n] = objective.BlockCost(branches[n], p[n]);
    };
  }

  const MinimizeResult result = algorithm_.Minimize(box);
  Fit fit = ScoredFit(problem, Name(), result.x);
  fit.cost_history = result.best_cost_history;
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
