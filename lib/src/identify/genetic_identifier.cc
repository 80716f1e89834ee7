#include "frictune/identify/genetic_identifier.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "frictune/identify/objective.h"

namespace frictune {
namespace {

// Parameters of the largest model (the base, every effect, eight ripple harmonics) fit
// on the stack of each cost call.
constexpr int kMaxParameters = 64;

}  // namespace

Fit GeneticIdentifier::Identify(const IdentifyProblem& problem) const {
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  if (layout.size() > kMaxParameters) {
    throw std::invalid_argument("the GA handles models of up to " +
                                std::to_string(kMaxParameters) + " parameters");
  }
  const ModelObjective objective(problem.model, *problem.data);
  // The GA searches the layout's coordinates (ln vs for the Stribeck speeds, which span
  // decades; the value itself elsewhere), or every parameter's value as the paper does.
  const bool layout_scales = scales_ == SearchScales::kLayout;
  auto decode = [&layout, layout_scales](const double* z, double* p) {
    if (layout_scales) {
      layout.FromSearch(z, p);
    } else {
      std::copy(z, z + layout.size(), p);
    }
  };
  BoxProblem box;
  box.lower = layout_scales ? layout.ToSearch(problem.bounds.lower) : problem.bounds.lower;
  box.upper = layout_scales ? layout.ToSearch(problem.bounds.upper) : problem.bounds.upper;
  box.cost = [&objective, &decode](const double* z) {
    std::array<double, kMaxParameters> p;
    decode(z, p.data());
    return objective.Cost(p.data());
  };
  // With no shared parameter the branches are independent terms of J_e: a child keeps a
  // parent's branch term when it inherits that branch's genes unchanged.
  if (objective.Blocks() > 1) {
    box.block_of = layout.CostBlocks();
    // A term reads only its own branch's parameters, so it decodes only those: branch
    // b's layout is the model's with every other branch's parameters on the linear
    // scale, which keeps them at their search coordinates (never read) at no exp each.
    std::vector<ParameterLayout> branch_layouts;
    for (int branch = 0; branch < objective.Blocks(); ++branch) {
      std::vector<ParameterSpec> specs = layout.specs();
      for (int j = 0; j < layout.size(); ++j) {
        if (!layout_scales || box.block_of[j] != branch) specs[j].scale = SearchScale::kLinear;
      }
      branch_layouts.emplace_back(std::move(specs));
    }
    // A generation's new terms come at once: every point is decoded first, then every
    // term evaluated, so that the exps overlap one another instead of each one delaying
    // its term.
    box.block_costs = [&objective, branch_layouts = std::move(branch_layouts),
                       size = layout.size()](int count, const int* branches,
                                             const double* const* z, double* costs) {
      // Scratch, kept to spare an allocation; it only grows, since a resize up after a
      // smaller generation would fill the new values with zeros first.
      thread_local std::vector<double> decoded;
      const std::size_t needed = static_cast<std::size_t>(count) * size;
      if (decoded.size() < needed) decoded.resize(needed);
      for (int n = 0; n < count; ++n) {
        branch_layouts[branches[n]].FromSearch(
            z[n], decoded.data() + static_cast<std::size_t>(n) * size);
      }
      for (int n = 0; n < count; ++n) {
        costs[n] = objective.BlockCost(
            branches[n], decoded.data() + static_cast<std::size_t>(n) * size);
      }
    };
  }

  const MinimizeResult result = algorithm_.Minimize(box);
  std::vector<double> params(layout.size());
  decode(result.x.data(), params.data());
  Fit fit = ScoredFit(problem, Name(), std::move(params));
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
