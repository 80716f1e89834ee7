#include "frictune/optimize/genetic_algorithm.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>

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

// Stochastic universal sampling on fitness 1 / cost (eq. (30)): `count` equally spaced
// pointers over the cumulative fitness with one random offset, then shuffled into a
// random mating order. Individuals with infinite cost get no share; if none has a
// finite one, all get an equal share.
void SelectParents(const double* costs, int size, int count, std::mt19937_64& rng,
                   std::vector<double>* cumulative, std::vector<int>* parents) {
  cumulative->resize(size);
  double total = 0.0;
  for (int i = 0; i < size; ++i) {
    total += std::isfinite(costs[i]) ? 1.0 / costs[i] : 0.0;
    (*cumulative)[i] = total;
  }
  if (!(total > 0.0 && std::isfinite(total))) {
    for (int i = 0; i < size; ++i) (*cumulative)[i] = i + 1.0;
    total = size;
  }
  const double spacing = total / count;
  double pointer = std::uniform_real_distribution<double>(0.0, spacing)(rng);
  parents->clear();
  int i = 0;
  for (int k = 0; k < count; ++k) {
    while (i < size - 1 && (*cumulative)[i] <= pointer) ++i;
    parents->push_back(i);
    pointer += spacing;
  }
  std::shuffle(parents->begin(), parents->end(), rng);
}

// Mutation step scales relative to a variable's range: eight decades.
constexpr double kStepScales[8] = {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};

int BestOf(const std::vector<double>& costs, int begin, int end) {
  return static_cast<int>(std::min_element(costs.begin() + begin, costs.begin() + end) -
                          costs.begin());
}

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

void GeneticAlgorithm::Breed(const BoxProblem& problem, const double* costs,
                             const double* terms, int size, const double* parents_pool,
                             double* children, double* child_terms, double p_m,
                             Workspace* work) const {
  const int d = problem.Dimension();
  const int blocks = work->blocks;
  const std::vector<int>& block_of = work->block_of;
  auto copy_terms = [&](int from, int to) {
    std::copy_n(terms + static_cast<std::size_t>(from) * blocks, blocks,
                child_terms + static_cast<std::size_t>(to) * blocks);
  };
  std::mt19937_64& rng = work->rng;
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  // Elitism: the island's best individual survives unchanged in its first slot.
  const int elite = static_cast<int>(std::min_element(costs, costs + size) - costs);
  std::copy_n(parents_pool + static_cast<std::size_t>(elite) * d, d, children);
  copy_terms(elite, 0);
  SelectParents(costs, size, size - 1, rng, &work->cumulative, &work->parents);
  for (int k = 0; k < size - 1; ++k) {
    std::copy_n(parents_pool + static_cast<std::size_t>(work->parents[k]) * d, d,
                children + static_cast<std::size_t>(k + 1) * d);
    copy_terms(work->parents[k], k + 1);
  }
  // A cost term whose variables crossover and mutation leave as they were in a parent
  // keeps that parent's value; the others are marked NaN, to be evaluated.
  const double unknown = std::numeric_limits<double>::quiet_NaN();
  // Uniform crossover of consecutive pairs: each gene swapped with probability 1/2.
  for (int k = 1; k + 1 < size; k += 2) {
    if (unit(rng) >= options_.crossover_probability) continue;
    double* a = children + static_cast<std::size_t>(k) * d;
    double* b = a + d;
    std::uint64_t bits = 0;
    // Per cost term: did a gene that differs between the mates move, or stay?
    work->swapped.assign(blocks, 0);
    work->kept.assign(blocks, 0);
    for (int j = 0; j < d; ++j, bits >>= 1) {
      if (j % 64 == 0) bits = rng();
      // Swap by masked XOR of the bit patterns: the coin is unpredictable, and a branch
      // on it would stall the pipeline at every other gene.
      const std::uint64_t mask = 0 - (bits & 1u);
      std::uint64_t x, y;
      std::memcpy(&x, &a[j], sizeof x);
      std::memcpy(&y, &b[j], sizeof y);
      const std::uint64_t differ = x ^ y;
      const std::uint64_t difference = differ & mask;
      x ^= difference;
      y ^= difference;
      work->swapped[block_of[j]] |= difference != 0;
      work->kept[block_of[j]] |= (differ & ~mask) != 0;
      std::memcpy(&a[j], &x, sizeof x);
      std::memcpy(&b[j], &y, sizeof y);
    }
    double* terms_a = child_terms + static_cast<std::size_t>(k) * blocks;
    double* terms_b = terms_a + blocks;
    for (int block = 0; block < blocks; ++block) {
      if (!work->swapped[block]) continue;  // as in its own parent
      if (work->kept[block]) {
        terms_a[block] = terms_b[block] = unknown;  // a mix of both parents
      } else {
        std::swap(terms_a[block], terms_b[block]);  // as in the other parent
      }
    }
  }
  // Mutation with probability p_m per gene. The genes to mutate are found by geometric
  // skips, one random draw per mutation rather than one per gene.
  if (p_m <= 0.0) return;
  const std::int64_t genes = static_cast<std::int64_t>(size - 1) * d;
  const double log_keep = std::log1p(-std::min(p_m, 1.0 - 1e-12));
  for (std::int64_t g = -1;;) {
    g += 1 + static_cast<std::int64_t>(std::floor(std::log1p(-unit(rng)) / log_keep));
    if (g >= genes) break;
    const int j = static_cast<int>(g % d);
    const double lower = problem.lower[j];
    const double upper = problem.upper[j];
    const double range = upper - lower;
    double& gene = children[d + g];
    child_terms[(1 + g / d) * blocks + block_of[j]] = unknown;
    // A uniform step in (-1, 1) x range x 10^-k with k uniform in {0, ..., 7}: the same
    // operator explores early and refines the elite late. One 64-bit draw gives k (top
    // three bits) and the step (53 low bits).
    const std::uint64_t draw = rng();
    const double step = static_cast<double>(draw & ((1ull << 53) - 1)) * 0x1p-52 - 1.0;
    double value = gene + range * kStepScales[draw >> 61] * step;
    if (value < lower) value = 2.0 * lower - value;
    if (value > upper) value = 2.0 * upper - value;
    if (value < lower || value > upper) value = lower + unit(rng) * range;
    gene = value;
  }
}

MinimizeResult GeneticAlgorithm::Minimize(const BoxProblem& problem) const {
  problem.Validate();
  const auto started = std::chrono::steady_clock::now();
  const int d = problem.Dimension();
  const int m = options_.population;
  const int islands = options_.islands;
  const int generations = options_.generations;
  const int threads = options_.threads > 0 ? options_.threads : omp_get_num_procs();
  // Island k holds individuals [IslandBegin(k), IslandBegin(k + 1)).
  auto island_begin = [m, islands](int k) { return k * m / islands; };
  auto individual = [d](std::vector<double>& pool, int i) {
    return pool.data() + static_cast<std::size_t>(i) * d;
  };

  Workspace work;
  work.rng.seed(options_.seed);
  work.blocks = problem.Blocks();
  work.block_of = work.blocks > 1 ? problem.block_of : std::vector<int>(d, 0);
  const int blocks = work.blocks;
  // Cost term b at x: the problem's split cost, or its whole cost when it has one term.
  auto term_cost = [&problem, blocks](int b, const double* x) {
    return blocks > 1 ? problem.block_cost(b, x) : problem.cost(x);
  };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> population(static_cast<std::size_t>(m) * d);
  std::vector<double> offspring(population.size());
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < d; ++j) {
      individual(population, i)[j] =
          problem.lower[j] + unit(work.rng) * (problem.upper[j] - problem.lower[j]);
    }
  }
  // Each individual's cost terms (NaN until evaluated) and their sum, its cost.
  std::vector<double> terms(static_cast<std::size_t>(m) * blocks,
                            std::numeric_limits<double>::quiet_NaN());
  std::vector<double> offspring_terms(terms.size());
  std::vector<double> costs(m);
  std::vector<double> migrants(static_cast<std::size_t>(islands) * d);
  std::vector<double> migrant_terms(static_cast<std::size_t>(islands) * blocks);
  std::vector<double> migrant_costs(islands);
  std::int64_t term_evaluations = 0;

  MinimizeResult result;
  result.cost = std::numeric_limits<double>::infinity();
  result.x.assign(population.begin(), population.begin() + d);
  result.termination = "generation limit reached";
  result.best_cost_history.reserve(generations);

  for (int t = 0; t < generations; ++t) {
    std::int64_t evaluated = 0;
    // An exception must not leave an OpenMP region: the first one is kept and rethrown.
    std::exception_ptr failure;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : evaluated)
    for (int i = 0; i < m; ++i) {
      double* own = &terms[static_cast<std::size_t>(i) * blocks];
      double sum = 0.0;
      for (int b = 0; b < blocks; ++b) {
        if (std::isnan(own[b])) {
          try {
            const double value = term_cost(b, individual(population, i));
            own[b] = std::isfinite(value) ? value : std::numeric_limits<double>::infinity();
          } catch (...) {
#pragma omp critical(frictune_genetic_failure)
            if (!failure) failure = std::current_exception();
            own[b] = std::numeric_limits<double>::infinity();
          }
          ++evaluated;
        }
        sum += own[b];
      }
      costs[i] = std::isfinite(sum) ? sum : std::numeric_limits<double>::infinity();
    }
    if (failure) std::rethrow_exception(failure);
    term_evaluations += evaluated;
    result.evaluations = (term_evaluations + blocks / 2) / blocks;
    result.iterations = t + 1;

    const int best = BestOf(costs, 0, m);
    if (costs[best] < result.cost) {
      result.cost = costs[best];
      std::copy_n(individual(population, best), d, result.x.begin());
    }
    result.best_cost_history.push_back(result.cost);
    const bool last = t + 1 == generations;
    if (options_.progress && (last || (t + 1) % options_.progress_interval == 0)) {
      options_.progress(t + 1, result.cost);
    }
    if (last) break;
    if (result.cost == 0.0) {
      result.termination = "zero cost reached";
      break;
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
        break;
      }
    }

    // Migration around the ring: each island's best replaces the next island's worst.
    if (islands > 1 && (t + 1) % options_.migration_interval == 0) {
      for (int k = 0; k < islands; ++k) {
        const int from = BestOf(costs, island_begin(k), island_begin(k + 1));
        std::copy_n(individual(population, from), d, &migrants[static_cast<std::size_t>(k) * d]);
        std::copy_n(&terms[static_cast<std::size_t>(from) * blocks], blocks,
                    &migrant_terms[static_cast<std::size_t>(k) * blocks]);
        migrant_costs[k] = costs[from];
      }
      for (int k = 0; k < islands; ++k) {
        const int next = (k + 1) % islands;
        const int worst = static_cast<int>(
            std::max_element(costs.begin() + island_begin(next),
                             costs.begin() + island_begin(next + 1)) -
            costs.begin());
        std::copy_n(&migrants[static_cast<std::size_t>(k) * d], d, individual(population, worst));
        std::copy_n(&migrant_terms[static_cast<std::size_t>(k) * blocks], blocks,
                    &terms[static_cast<std::size_t>(worst) * blocks]);
        costs[worst] = migrant_costs[k];
      }
    }

    // Adaptive mutation probability, p_m(t) = p_m0 - (p_m0 - p_mT) t / T.
    const double p_m = options_.mutation_start -
                       (options_.mutation_start - options_.mutation_end) * t / generations;
    for (int k = 0; k < islands; ++k) {
      const int begin = island_begin(k);
      Breed(problem, &costs[begin], &terms[static_cast<std::size_t>(begin) * blocks],
            island_begin(k + 1) - begin, individual(population, begin),
            individual(offspring, begin), &offspring_terms[static_cast<std::size_t>(begin) * blocks],
            p_m, &work);
    }
    population.swap(offspring);
    terms.swap(offspring_terms);
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace frictune
