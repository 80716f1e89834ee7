#include "frictune/optimize/genetic_algorithm.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "genetic_operators.h"
#include "island_epochs.h"
#include "worker_team.h"

namespace frictune {
namespace {

void RequireProbability(const char* name, double value) {
  if (!(value >= 0.0 && value <= 1.0)) {
    std::ostringstream message;
    message << name << " must be in [0, 1], while a value of " << value << " was given";
    throw std::invalid_argument(message.str());
  }
}

void RequireAtLeast(const char* name, int value, int minimum) {
  if (value < minimum) {
    std::ostringstream message;
    message << name << " must be at least " << minimum << ", while a value of " << value
            << " was given";
    throw std::invalid_argument(message.str());
  }
}

// One island: its individuals, its own random stream, and what its latest epochs (the
// generations between two migrations) left for the merge, in a ring of records.
struct Island {
  internal::Rng rng;
  internal::Population population, offspring;
  double best = std::numeric_limits<double>::infinity();
  // Each generation at which the island's best cost fell, with that individual.
  struct Improvement {
    int generation;
    double cost;
    std::vector<double> x;
  };
  struct Epoch {
    std::vector<Improvement> improvements;
    std::int64_t term_evaluations = 0;
    std::exception_ptr failure;  // the cost function's exception, which stopped the island
    internal::Population migrant;  // the island's best at the epoch's end, for the next
  };
  std::vector<Epoch> epochs;
  // Scratch: the terms to evaluate this generation, each an individual, its term and its
  // genes, and the values they get.
  std::vector<int> owners, blocks;
  std::vector<const double*> points;
  std::vector<double> values;
};

}  // namespace

GeneticAlgorithm::GeneticAlgorithm(Options options) : options_(std::move(options)) {
  RequireAtLeast("population", options_.population, 2);
  RequireAtLeast("generations", options_.generations, 1);
  RequireAtLeast("islands", options_.islands, 1);
  RequireAtLeast("population per island", options_.population / options_.islands, 2);
  RequireAtLeast("migration interval", options_.migration_interval, 1);
  RequireAtLeast("threads", options_.threads, 0);
  RequireAtLeast("stall generations", options_.stall_generations, 0);
  RequireAtLeast("progress interval", options_.progress_interval, 1);
  RequireProbability("crossover probability", options_.crossover_probability);
  RequireProbability("initial mutation probability", options_.mutation_start);
  RequireProbability("final mutation probability", options_.mutation_end);
  if (!(options_.stall_tolerance >= 0.0)) {
    std::ostringstream message;
    message << "stall tolerance must be >= 0, while a value of " << options_.stall_tolerance
            << " was given";
    throw std::invalid_argument(message.str());
  }
}


GeneticAlgorithm::Options GeneticAlgorithm::Paper() {
  Options options;
  options.islands = 1;
  options.mutation_step = MutationStep::kUniform;
  return options;
}

MinimizeResult GeneticAlgorithm::Minimize(const BoxProblem& problem) const {
  problem.Validate();
  const auto started = std::chrono::steady_clock::now();
  const int d = problem.Dimension();
  const int m = options_.population;
  const int island_count = options_.islands;
  const int generations = options_.generations;
  const int blocks = problem.Blocks();
  const internal::GeneLayout genes(problem.lower, problem.upper,
                                   blocks > 1 ? problem.block_of : std::vector<int>(d, 0),
                                   problem.log_scale);
  // Cost terms blocks[n] at points[n]: the problem's split cost, batched when it can
  // be, or its whole cost when it has one term.
  auto term_costs = [&problem, blocks](int count, const int* terms,
                                       const double* const* points, double* values) {
    if (blocks > 1 && problem.block_costs) {
      problem.block_costs(count, terms, points, values);
    } else {
      for (int n = 0; n < count; ++n) {
        values[n] = blocks > 1 ? problem.block_cost(terms[n], points[n]) : problem.cost(points[n]);
      }
    }
  };

  // Island k holds individuals k M / K .. (k + 1) M / K - 1 of the population, drawn
  // uniformly in the box, in search coordinates, from its own stream.
  std::vector<Island> islands(island_count);
  for (int k = 0; k < island_count; ++k) {
    Island& island = islands[k];
    const int size = (k + 1) * m / island_count - k * m / island_count;
    std::seed_seq seed{static_cast<std::uint32_t>(options_.seed),
                       static_cast<std::uint32_t>(options_.seed >> 32),
                       static_cast<std::uint32_t>(k)};
    island.rng.seed(seed);
    island.population = internal::Population(size, d, blocks, genes.log_genes);
    island.offspring = internal::Population(size, d, blocks, genes.log_genes);
    for (auto* scratch : {&island.owners, &island.blocks}) scratch->resize(size * blocks);
    island.points.resize(size * blocks);
    island.values.resize(size * blocks);
    for (int i = 0; i < size; ++i) {
      for (int j = 0; j < d; ++j) {
        genes.Set(j,
                  genes.lower[j] +
                      internal::UnitDraw(island.rng) * (genes.upper[j] - genes.lower[j]),
                  island.population.Genes(i));
      }
    }
  }

  // Evaluates what the island's population does not know yet, counting into `epoch`;
  // false if the cost function threw.
  auto evaluate = [&](Island& island, Island::Epoch& epoch) {
    internal::Population& population = island.population;
    // First the list of unknown terms, gathered without a branch per term: which ones
    // they are is as random as the crossovers and mutations that made them.
    int count = 0;
    for (int i = 0; i < population.size; ++i) {
      const double* terms = population.Terms(i);
      for (int b = 0; b < blocks; ++b) {
        island.owners[count] = i;
        island.blocks[count] = b;
        island.points[count] = population.Genes(i);
        count += std::isnan(terms[b]);
      }
    }
    try {
      term_costs(count, island.blocks.data(), island.points.data(), island.values.data());
    } catch (...) {
      epoch.failure = std::current_exception();
      return false;
    }
    for (int n = 0; n < count; ++n) {
      const double value = island.values[n];
      population.Terms(island.owners[n])[island.blocks[n]] =
          std::isfinite(value) ? value : std::numeric_limits<double>::infinity();
    }
    epoch.term_evaluations += count;
    for (int i = 0; i < population.size; ++i) {
      const double* terms = population.Terms(i);
      double sum = 0.0;
      for (int b = 0; b < blocks; ++b) sum += terms[b];
      population.costs[i] = std::isfinite(sum) ? sum : std::numeric_limits<double>::infinity();
    }
    return true;
  };
  const int interval = options_.migration_interval;
  const int epochs = (generations + interval - 1) / interval;
  const bool migrate = island_count > 1;
  internal::IslandEpochs schedule(island_count, epochs);
  const int window = schedule.Window();
  for (Island& island : islands) island.epochs.resize(window);
  // Epoch e of island k: generations [e I, min((e + 1) I, T)), after taking in the best
  // of island k - 1 at the end of epoch e - 1 (it replaces the worst individual), and
  // ending with its own best set aside for island k + 1. Every island picks its migrant
  // before it takes one in, as when all migrants are chosen before any is placed.
  auto run_epoch = [&](int k, int e) {
    Island& island = islands[k];
    Island::Epoch& epoch = island.epochs[e % window];
    epoch = Island::Epoch{};
    if (e > 0) {
      const Island::Epoch& before = island.epochs[(e - 1) % window];
      const Island::Epoch& sender =
          islands[(k + island_count - 1) % island_count].epochs[(e - 1) % window];
      // A failure stops the island and those after it; the merge of its epoch reports it.
      for (const Island::Epoch* input : {&before, &sender}) {
        if (input->failure) {
          epoch.failure = input->failure;
          return;
        }
      }
      if (migrate) internal::Immigrate(sender.migrant, &island.population);
    }
    const int end = std::min((e + 1) * interval, generations);
    for (int t = e * interval; t < end; ++t) {
      if (t > 0) {
        internal::Breed(options_, internal::MutationProbability(options_, t - 1), genes,
                        island.rng, island.population, &island.offspring);
        std::swap(island.population, island.offspring);
      }
      if (!evaluate(island, epoch)) return;
      const int best = island.population.Best();
      if (island.population.costs[best] < island.best) {
        island.best = island.population.costs[best];
        const double* x = island.population.Genes(best);
        epoch.improvements.push_back({t, island.best, std::vector<double>(x, x + d)});
      }
    }
    if (migrate && end < generations) {
      epoch.migrant = internal::Emigrant(island.population);
    }
  };

  MinimizeResult result;
  result.cost = std::numeric_limits<double>::infinity();
  result.x.assign(islands[0].population.Genes(0), islands[0].population.Genes(0) + d);
  result.termination = "generation limit reached";
  result.best_cost_history.reserve(generations);
  std::int64_t term_evaluations = 0;
  // The run's best after each generation of epoch e, island by island, and the stop
  // rules; false once the run stops.
  auto merge = [&](int e) {
    for (const Island& island : islands) {
      const Island::Epoch& epoch = island.epochs[e % window];
      if (epoch.failure) std::rethrow_exception(epoch.failure);
      term_evaluations += epoch.term_evaluations;
    }
    result.evaluations = (term_evaluations + blocks / 2) / blocks;
    std::vector<std::size_t> next(island_count, 0);
    const int end = std::min((e + 1) * interval, generations);
    for (int t = e * interval; t < end; ++t) {
      for (int k = 0; k < island_count; ++k) {
        const auto& improvements = islands[k].epochs[e % window].improvements;
        if (next[k] < improvements.size() && improvements[next[k]].generation == t) {
          if (improvements[next[k]].cost < result.cost) {
            result.cost = improvements[next[k]].cost;
            result.x = improvements[next[k]].x;
          }
          ++next[k];
        }
      }
      result.best_cost_history.push_back(result.cost);
      result.iterations = t + 1;
      const bool last = t + 1 == generations;
      if (options_.progress && (last || (t + 1) % options_.progress_interval == 0)) {
        options_.progress(t + 1, result.cost);
      }
      if (last) return false;
      if (result.cost == 0.0) {
        result.termination = "zero cost reached";
        return false;
      }
      const int stall = options_.stall_generations;
      if (stall > 0 && t >= stall) {
        const double before = result.best_cost_history[t - stall];
        if (before - result.cost <= options_.stall_tolerance * std::abs(before)) {
          std::ostringstream reason;
          reason << "stalled: best cost improved by at most " << options_.stall_tolerance
                 << " (relative) in " << stall << " generations";
          result.termination = reason.str();
          if (options_.progress) options_.progress(t + 1, result.cost);
          return false;
        }
      }
    }
    return true;
  };

  const int threads = std::min(internal::ThreadCount(options_.threads), island_count);
  internal::WorkerTeam team(threads);
  schedule.Run(team, run_epoch, merge);  // the progress calls come from this thread
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace frictune
