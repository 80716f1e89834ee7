#include "frictune/identify/nlopt_identifier.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "frictune/identify/initial_guess.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/stribeck_derivatives.h"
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

// The cost as the minimiser sees it: u holds the free parameters, with each Stribeck
// speed as log(vs).
struct Encoding {
  StribeckParameters start;  // the full parameter vector, fixed entries as started
  std::vector<int> free;     // index into `start` of each u

  StribeckParameters Decode(const double* u) const {
    StribeckParameters point = start;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const bool log = StribeckParameters::IsStribeckSpeed(free[k]);
      point[free[k]] = log ? std::exp(u[k]) : u[k];
    }
    return point;
  }
};

}  // namespace

bool IsNloptAlgorithm(const std::string& name) { return NloptMinimizer::IsAlgorithm(name); }

NloptIdentifier::NloptIdentifier(Options options) : options_(std::move(options)) {
  NloptMinimizer{MinimizerOptions(options_)};  // checks the settings
}

Fit NloptIdentifier::Identify(const IdentifyProblem& problem) const {
  problem.bounds.Validate();
  const Measurements& data = *problem.data;
  const StribeckObjective objective(data);
  const StribeckDerivatives derivatives(data);
  const auto started = std::chrono::steady_clock::now();

  Encoding encoding;
  encoding.start = problem.start ? ClampToBounds(*problem.start, problem.bounds)
                                 : DataDerivedGuess(data, problem.bounds);
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    if (i < 4 ? objective.HasPositive() : objective.HasNegative()) encoding.free.push_back(i);
  }
  const std::size_t n = encoding.free.size();
  BoxProblem box;
  box.lower.resize(n);
  box.upper.resize(n);
  std::vector<double> u(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = encoding.free[k];
    const bool log = StribeckParameters::IsStribeckSpeed(i);
    box.lower[k] = log ? std::log(problem.bounds.lower[i]) : problem.bounds.lower[i];
    box.upper[k] = log ? std::log(problem.bounds.upper[i]) : problem.bounds.upper[i];
    u[k] = log ? std::log(encoding.start[i]) : encoding.start[i];
  }
  box.cost = [&](const double* x) { return objective.Cost(encoding.Decode(x).data()); };
  const auto cost_and_gradient = [&](const double* x, double* gradient) {
    const StribeckParameters point = encoding.Decode(x);
    double full[StribeckParameters::kSize];
    const double cost = derivatives.CostAndGradient(point.data(), full);
    for (std::size_t k = 0; k < n; ++k) {
      // Chain rule through vs = exp(u).
      const bool log = StribeckParameters::IsStribeckSpeed(encoding.free[k]);
      gradient[k] = full[encoding.free[k]] * (log ? point[encoding.free[k]] : 1.0);
    }
    return cost;
  };
  const double initial_cost = objective.Cost(encoding.start.data());

  const NloptMinimizer minimizer(MinimizerOptions(options_));
  const NloptMinimizer::Result result = minimizer.Minimize(box, u, cost_and_gradient);

  Fit fit;
  fit.method = Name();
  fit.params = encoding.Decode(result.x.data());
  fit.bounds = problem.bounds;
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
  ScoreFit(data, &fit);
  stage.final_cost = fit.cost;
  RecordStage(stage, &fit);
  return fit;
}

}  // namespace frictune
