#include "frictune/tune/tuner.h"


#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "frictune/optimize/genetic_algorithm.h"
#include "frictune/optimize/nlopt_minimizer.h"
#include "frictune/validation.h"

#include "../optimize/worker_team.h"

namespace frictune {
namespace {

// "ga", "nlopt:ALG[:LOCAL]" or "ga+nlopt:ALG[:LOCAL]" taken apart.
struct Plan {
  bool ga = false;
  std::string nlopt, local = "LN_BOBYQA";  // empty nlopt: no NLopt stage
};

Plan ParseOptimizer(const std::string& text) {
  Plan plan;
  std::string rest = text;
  if (rest == "ga") {
    plan.ga = true;
    return plan;
  }
  if (rest.rfind("ga+", 0) == 0) {
    plan.ga = true;
    rest = rest.substr(3);
  }
  const std::size_t colon = rest.find(':');
  if (rest.rfind("nlopt:", 0) != 0 || colon + 1 >= rest.size()) {
    throw std::invalid_argument("optimizer must be ga, nlopt:ALG[:LOCAL] or ga+nlopt:ALG[:LOCAL], "
                                "while '" + text + "' was given");
  }
  rest = rest.substr(colon + 1);
  const std::size_t second = rest.find(':');
  plan.nlopt = rest.substr(0, second);
  if (second != std::string::npos) plan.local = rest.substr(second + 1);
  NloptMinimizer::Options check;  // names checked now, not after the GA stage
  check.algorithm = plan.nlopt;
  check.local_algorithm = plan.local;
  NloptMinimizer{check};
  return plan;
}

// The GA's share of a budget: all of it, or for ga+nlopt all but the polish share.
std::int64_t GaBudget(const Plan& plan, std::int64_t budget, double polish_share) {
  if (plan.nlopt.empty()) return budget;
  return std::llround(static_cast<double>(budget) * (1.0 - polish_share));
}

// The smallest budget of at least 10 whose GA share holds one generation of the
// population and, for ga+nlopt, leaves NLopt at least one evaluation.
std::int64_t SmallestBudget(const Plan& plan, int population, double polish_share) {
  const auto fits = [&](std::int64_t budget) {
    return budget >= 10 && GaBudget(plan, budget, polish_share) >= population &&
           (plan.nlopt.empty() || budget > GaBudget(plan, budget, polish_share));
  };
  // Near the answer, then step to it: GaBudget rounds.
  std::int64_t budget = population;
  if (!plan.nlopt.empty()) {
    budget = std::llround(std::max(std::ceil(population / (1.0 - polish_share)),
                                   std::ceil(0.5 / polish_share)));
  }
  while (fits(budget - 1)) --budget;
  while (!fits(budget)) ++budget;
  return budget;
}

}  // namespace

void TunerOptions::Validate() const {
  const Plan plan = ParseOptimizer(optimizer);
  if (budget < 10) {
    throw std::invalid_argument("budget must be >= 10 evaluations, while " +
                                std::to_string(budget) + " was given");
  }
  if (threads < 0) {
    throw std::invalid_argument("threads must be >= 0, while " + std::to_string(threads) +
                                " was given");
  }
  if (population < 4) {
    throw std::invalid_argument("population must be >= 4, while " + std::to_string(population) +
                                " was given");
  }
  if (stall_generations < 0) {
    throw std::invalid_argument("stall_generations must be >= 0, while " +
                                std::to_string(stall_generations) + " was given");
  }
  RequireInRange("polish_share", polish_share, 1e-9, 1.0 - 1e-9);
  // The budget is a hard cap, and the GA cannot run less than one generation.
  if (!plan.ga) return;
  const std::int64_t smallest = SmallestBudget(plan, population, polish_share);
  if (budget < smallest) {
    throw std::invalid_argument(
        "budget " + std::to_string(budget) + " leaves the GA " +
        std::to_string(GaBudget(plan, budget, polish_share)) +
        " evaluations, fewer than one generation of its population of " +
        std::to_string(population) + "; give a budget of at least " + std::to_string(smallest) +
        " or a smaller population");
  }
}

Tuner::Tuner(TunerOptions options) : options_(std::move(options)) { options_.Validate(); }

TuneResult Tuner::Tune(const TuningObjective& objective, const std::vector<double>& start) const {
  const std::vector<TunedVariable>& variables = objective.variables();
  if (start.size() != variables.size()) {
    throw std::invalid_argument("the start has " + std::to_string(start.size()) +
                                " values for " + std::to_string(variables.size()) + " variables");
  }
  const auto began = std::chrono::steady_clock::now();
  const Plan plan = ParseOptimizer(options_.optimizer);
  const int threads = internal::ThreadCount(options_.threads);
  const std::size_t n = variables.size();
  const auto values_of = [&variables, n](const double* u) {
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) values[i] = variables[i].FromSearch(u[i]);
    return values;
  };

  TuneResult result;
  result.start = start;
  for (std::size_t i = 0; i < n; ++i) {
    result.start[i] = std::clamp(start[i], variables[i].lower, variables[i].upper);
  }
  result.before = objective.Evaluate(result.start, threads);
  std::vector<double> best_u(n);
  for (std::size_t i = 0; i < n; ++i) best_u[i] = variables[i].ToSearch(result.start[i]);
  double best = result.before.objective;

  BoxProblem box;
  for (const TunedVariable& v : variables) {
    box.lower.push_back(v.ToSearch(v.lower));
    box.upper.push_back(v.ToSearch(v.upper));
  }
  std::string termination;

  if (plan.ga) {
    const double j0 = result.before.objective;
    const double temperature =
        j0 > 0.0 && j0 < objective.settings().failure_cost ? j0 : 1.0;
    // exp overflows past 709; a cost that far above the temperature has fitness 0 anyway.
    box.cost = [&](const double* u) {
      const double j = objective.Evaluate(values_of(u), 1).objective;
      return std::exp(std::min(j / temperature, 700.0));
    };
    const auto objective_of = [temperature](double cost) { return temperature * std::log(cost); };
    GeneticAlgorithm::Options ga;
    ga.population = options_.population;
    // Whole generations within the GA's share: the budget is never overrun.
    ga.generations = static_cast<int>(std::min<std::int64_t>(
        GaBudget(plan, options_.budget, options_.polish_share) / ga.population,
        std::numeric_limits<int>::max()));
    ga.islands = 2;
    ga.migration_interval = 10;
    ga.threads = threads;
    ga.seed = options_.seed;
    ga.stall_generations = options_.stall_generations;
    ga.stall_tolerance = 1e-6;
    ga.progress_interval = 5;
    if (options_.progress) {
      ga.progress = [&](int generation, double cost) {
        options_.progress("ga", static_cast<std::int64_t>(generation) * ga.population,
                          objective_of(cost));
      };
    }
    const MinimizeResult found = GeneticAlgorithm(ga).Minimize(box);
    result.evaluations += found.evaluations;
    for (const double cost : found.best_cost_history) {
      result.objective_history.push_back(objective_of(cost));
    }
    termination = "ga: " + found.termination;
    const double j = objective_of(found.cost);
    if (j < best) {
      best = j;
      best_u = found.x;
    }
  }
  if (!plan.nlopt.empty()) {
    box.cost = [&](const double* u) { return objective.Evaluate(values_of(u), threads).objective; };
    NloptMinimizer::Options nlopt;
    nlopt.algorithm = plan.nlopt;
    nlopt.local_algorithm = plan.local;
    nlopt.max_evaluations = options_.budget - result.evaluations;
    nlopt.relative_x_tolerance = 1e-4;
    nlopt.relative_f_tolerance = 1e-6;
    nlopt.seed = options_.seed;
    nlopt.progress_interval = 20;
    if (options_.progress) {
      nlopt.progress = [&](std::int64_t evaluations, double cost) {
        options_.progress("nlopt", evaluations, cost);
      };
    }
    const NloptMinimizer::Result found = NloptMinimizer(nlopt).Minimize(box, best_u);
    result.evaluations += found.evaluations;
    // NLopt starts from the GA's best, so its history continues the GA's running best.
    double best_so_far = result.objective_history.empty() ? HUGE_VAL
                                                          : result.objective_history.back();
    for (const double cost : found.best_cost_history) {
      best_so_far = std::min(best_so_far, cost);
      result.objective_history.push_back(best_so_far);
    }
    termination += std::string(termination.empty() ? "" : "; ") + "nlopt:" + plan.nlopt + ": " +
                   found.termination;
    if (found.cost < best) {
      best = found.cost;
      best_u = found.x;
    }
  }

  result.tuned = values_of(best_u.data());
  result.after = objective.Evaluate(result.tuned, threads);
  if (!(result.after.objective < result.before.objective)) {
    result.tuned = result.start;
    result.after = result.before;
    termination += "; no candidate beat the start, which is kept";
  }
  result.termination = termination;
  result.unmet = objective.UnmetRequirements(result.after);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return result;
}

}  // namespace frictune
