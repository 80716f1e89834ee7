#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "frictune/optimize/box_problem.h"

namespace frictune {

// The genetic algorithm of the paper's section 3.3, as a generic box-bounded minimiser.
//
// The population starts uniformly at random inside the box. Each generation: evaluate
// every individual (in parallel), keep the best one unchanged (elitism), select parents
// by stochastic universal sampling on the fitness 1 / cost (eq. (30)), pair them in
// random order, apply uniform crossover with probability p_c and mutate each gene with
// the adaptive probability p_m(t) = p_m0 - (p_m0 - p_mT) t / T (0.1 - 0.099 t / T in the
// paper). A mutation adds a uniform step in (-1, 1) times the variable's range times
// 10^-k, k drawn uniformly from {0, ..., 7}, reflected into the box, so the same
// operator explores early and refines the elite late.
//
// The population of M is split into islands that breed apart (each with its own elite)
// and pass their best individual to the next island every migration_interval
// generations. Deceptive problems such as the paper's Table 2 trap one panmictic
// population in a local basin in about one run of eight; islands keep several basins
// alive until one proves best (docs/method.md has the measurements). islands = 1 is the
// single-population GA.
//
// A child left identical to its parent by crossover and mutation (the elite, and late in
// a run many others) inherits its parent's cost instead of being evaluated again. For a
// cost split into terms over groups of variables (BoxProblem::block_cost), the same
// holds term by term: a child whose group of variables equals either parent's keeps that
// parent's term. `evaluations` counts the cost calls actually made (terms pro rata), at
// most M T; the search itself is the same with or without the split.
//
// Deterministic for a seed: the random stream is drawn on one thread only and the costs
// are independent of evaluation order, so the result is bit-identical for any number
// of threads.
class GeneticAlgorithm {
 public:
  struct Options {
    int population = 300;                 // M, >= 2
    int generations = 10000;              // T, >= 1
    int islands = 4;                      // subpopulations, each of >= 2 individuals
    int migration_interval = 500;         // generations between migrations, >= 1
    double crossover_probability = 0.9;   // p_c, in [0, 1]
    double mutation_start = 0.1;          // p_m at t = 0, in [0, 1]
    double mutation_end = 0.001;          // p_m at t = T, in [0, 1]
    int threads = 0;                      // worker threads, 0 = all cores
    std::uint64_t seed = 1;
    // Stall stop, off when 0: stop once the best cost has fallen by less than
    // stall_tolerance (relative) over this many generations.
    int stall_generations = 0;
    double stall_tolerance = 1e-12;
    // Called every progress_interval generations and after the last, from the calling
    // thread, with the generation count so far and the best cost.
    std::function<void(int generation, double best_cost)> progress;
    int progress_interval = 100;
  };

  // Throws std::invalid_argument naming the bad setting and its value.
  explicit GeneticAlgorithm(Options options);

  MinimizeResult Minimize(const BoxProblem& problem) const;

  const Options& options() const { return options_; }

 private:
  struct Workspace {
    std::mt19937_64 rng;
    int blocks = 1;              // cost terms
    std::vector<int> block_of;   // cost term of each variable
    std::vector<double> cumulative;
    std::vector<int> parents;
    std::vector<unsigned char> swapped, kept;
  };
  // One island's next generation: elite, selection, crossover and mutation of the `size`
  // individuals at `parents_pool` (costs `costs`, cost terms `terms`) into `children`,
  // with `child_terms` set to a parent's value for a term the child inherits unchanged
  // and NaN for one that must be evaluated.
  void Breed(const BoxProblem& problem, const double* costs, const double* terms, int size,
             const double* parents_pool, double* children, double* child_terms, double p_m,
             Workspace* work) const;
  Options options_;
};

}  // namespace frictune
