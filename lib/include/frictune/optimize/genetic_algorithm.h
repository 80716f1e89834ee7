#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "frictune/optimize/box_problem.h"

namespace frictune {

// The genetic algorithm of the paper's section 3.3, as a generic box-bounded minimiser.
//
// The population starts uniformly at random inside the box. Each generation: evaluate
// every individual, keep the best one unchanged (elitism), select parents by stochastic
// universal sampling on the fitness 1 / cost (eq. (30); costs are expected >= 0), pair
// them in random order, apply uniform crossover with probability p_c and mutate each
// gene with the adaptive probability p_m(t) = p_m0 - (p_m0 - p_mT) t / T (0.1 -
// 0.099 t / T in the paper). A mutation adds a uniform step in (-1, 1) times the
// variable's range, reflected into the box; with MutationStep::kDecades (the default)
// the step is further scaled by 10^-k, k drawn uniformly from {0, ..., 7}, so the same
// operator explores early and refines the elite late.
//
// The population of M is split into islands that breed apart (each with its own elite
// and its own random stream, seeded from the seed and the island's index) and pass their
// best individual to the next island every migration_interval generations. Deceptive
// problems such as the paper's Table 2 trap one panmictic population in a local basin;
// islands keep several basins alive until one proves best (docs/method.md has the
// measurements). islands = 1 is the single-population GA; Paper() gives the paper's GA
// exactly.
//
// Parallelism is by island and epoch (the generations between two migrations): a
// thread takes the next epoch of an island as soon as that island's previous epoch and
// the one of the island that sends it a migrant are done, so there is no barrier where
// every thread waits for the slowest island, and a thread with nothing ready sleeps.
// More threads than islands are not used. The result depends on the seed only, bit for
// bit, never on the thread count or the scheduling.
//
// A child left identical to its parent by crossover and mutation (the elite, and late in
// a run many others) inherits its parent's cost instead of being evaluated again. For a
// cost split into terms over groups of variables (BoxProblem::block_cost), the same
// holds term by term: a child whose group of variables equals either parent's keeps that
// parent's term. A generation's new terms go to BoxProblem::block_costs in one call when
// the problem has it. `evaluations` counts the cost calls actually made (terms pro rata),
// at most M T; the search itself is the same with or without the split or the batch.
//
// A variable on a log scale (BoxProblem::log_scale) is searched as ln x: drawn, crossed
// and mutated in ln x, while each individual keeps x beside it, so that an exp is taken
// once per mutation of the gene rather than at every cost call, which reads x where it
// lies. The search is bit for bit the one of a problem posed in ln x whose cost takes
// the exp itself.
class GeneticAlgorithm {
 public:
  enum class MutationStep {
    kDecades,  // uniform in (-1, 1) x range x 10^-k, k uniform in {0, ..., 7}
    kUniform,  // uniform in (-1, 1) x range
  };
  struct Options {
    int population = 300;                 // M, >= 2
    int generations = 10000;              // T, >= 1
    int islands = 4;                      // subpopulations, each of >= 2 individuals
    int migration_interval = 500;         // generations between migrations, >= 1
    double crossover_probability = 0.9;   // p_c, in [0, 1]
    double mutation_start = 0.1;          // p_m at t = 0, in [0, 1]
    double mutation_end = 0.001;          // p_m at t = T, in [0, 1]
    MutationStep mutation_step = MutationStep::kDecades;
    int threads = 0;                      // threads, 0 = all cores; at most `islands` used
    std::uint64_t seed = 1;
    // Stall stop, off when 0: stop once the best cost has fallen by less than
    // stall_tolerance (relative) over this many generations.
    int stall_generations = 0;
    double stall_tolerance = 1e-12;
    // Called for every progress_interval-th generation and the last, in order, from the
    // calling thread, with the generation count so far and the best cost. The calls come
    // in bursts, one per epoch once every island has finished it, for its generations.
    std::function<void(int generation, double best_cost)> progress;
    int progress_interval = 100;
  };

  // The GA exactly as the paper's section 3.3 describes it: one population of M = 300
  // for T = 10,000 generations, p_c = 0.9, p_m from 0.1 to 0.001, mutation steps uniform
  // over the whole range.
  static Options Paper();

  // Throws std::invalid_argument naming the bad setting and its value.
  explicit GeneticAlgorithm(Options options);

  MinimizeResult Minimize(const BoxProblem& problem) const;

  const Options& options() const { return options_; }

 private:
  Options options_;
};

}  // namespace frictune
