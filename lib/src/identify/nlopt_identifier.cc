#include "frictune/identify/nlopt_identifier.h"

#include <chrono>
#include <vector>

#include "frictune/identify/initial_guess.h"
#include "frictune/identify/model_derivatives.h"
#include "frictune/identify/objective.h"
#include "frictune/optimize/nlopt_minimizer.h"

namespace frictune {
namespace {

NloptMinimizer::Options MinimizerOptions(const NloptIdentifier::Options& options) {
  NloptMinimizer::Options m;
  m.algorithm = options.algorithm;
  m.local_algorithm = options.local_algorithm;
  m.max_evaluations = options.max_evaluations;
  m.relative_x_tolerance = options.relative_x_tolerance;
  m.relative_f_tolerance = options.relative_f_tolerance;
  m.max_seconds = options.max_seconds;
  m.seed = options.seed;
  return m;
}

// The cost as the minimiser sees it: u holds the free parameters, the others stay as
// started.
struct FreeParameters {
  std::vector<double> start;  // the full parameter vector, fixed entries as started
  std::vector<int> free;      // index into `start` of each u

  std::vector<double> Decode(const double* u) const {
    std::vector<double> point = start;
    for (std::size_t k = 0; k < free.size(); ++k) point[free[k]] = u[k];
    return point;
  }
};

}  // namespace

bool IsNloptAlgorithm(const std::string& name) { return NloptMinimizer::IsAlgorithm(name); }

NloptIdentifier::NloptIdentifier(Options options) : options_(std::move(options)) {
  NloptMinimizer{MinimizerOptions(options_)};  // checks the settings
}

Fit NloptIdentifier::Identify(const IdentifyProblem& problem) const {
  const ParameterLayout layout = problem.model.Layout(DataScale{});
  layout.Validate(problem.bounds);
  const ModelData& data = *problem.data;
  const ModelObjective objective(problem.model, data);
  const ModelDerivatives derivatives(problem.model, data);
  const auto started = std::chrono::steady_clock::now();

  FreeParameters parameters;
  parameters.start = problem.start ? ClampToBounds(*problem.start, problem.bounds)
                                   : DataDerivedGuess(problem.model, data, problem.bounds);
  const std::vector<bool> fitted = FittedParameters(layout, data);
  for (int i = 0; i < layout.size(); ++i) {
    if (fitted[i]) parameters.free.push_back(i);
  }
  const std::size_t n = parameters.free.size();
  // NLopt searches the layout's scales (ln vs for the Stribeck speeds).
  const std::vector<bool> log_scaled = layout.LogScaled();
  BoxProblem box;
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = parameters.free[k];
    box.lower.push_back(problem.bounds.lower[i]);
    box.upper.push_back(problem.bounds.upper[i]);
    box.log_scale.push_back(log_scaled[i]);
    u[k] = parameters.start[i];
  }
  box.cost = [&](const double* x) { return objective.Cost(parameters.Decode(x).data()); };
  const auto cost_and_gradient = [&](const double* x, double* gradient) {
    const std::vector<double> point = parameters.Decode(x);
    std::vector<double> full(point.size());
    const double cost = derivatives.CostAndGradient(point.data(), full.data());
    for (std::size_t k = 0; k < n; ++k) gradient[k] = full[parameters.free[k]];
    return cost;
  };
  const double initial_cost = objective.Cost(parameters.start.data());

  const NloptMinimizer minimizer(MinimizerOptions(options_));
  const NloptMinimizer::Result result = minimizer.Minimize(box, u, cost_and_gradient);

  Fit fit = ScoredFit(problem, Name(), parameters.Decode(result.x.data()));
  FitStage stage;
  stage.method = Name();
  stage.termination = result.termination;
  if (NloptMinimizer::NeedsLocalAlgorithm(options_.algorithm)) {
    stage.message = "local " + options_.local_algorithm;
  }
  stage.evaluations = result.evaluations;
  stage.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  stage.initial_cost = initial_cost;
  if (result.failed) fit.notes.push_back("NLopt stopped with " + stage.termination);
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
