#pragma once

// The operators of the genetic algorithm (paper, section 3.3), each a small function of
// its inputs and a random stream, so that tests can check each one against its
// definition. GeneticAlgorithm composes them; nothing outside lib/src/optimize uses them.

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "frictune/optimize/genetic_algorithm.h"

namespace frictune::internal {

using Rng = std::mt19937_64;

// Draws from the stream defined here rather than by std:: distributions, whose
// algorithms differ between standard libraries: a seed gives the same run everywhere.
// Uniform in [0, 1), 53 random bits.
inline double UnitDraw(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1p-53; }
// Uniform in {0, ..., n - 1} by the multiply-shift method, without division; its bias,
// n / 2^64, is far below anything a GA can resolve.
inline std::uint32_t IndexDraw(Rng& rng, std::uint32_t n) {
  return static_cast<std::uint32_t>((static_cast<unsigned __int128>(rng()) * n) >> 64);
}

// Fitness of eq. (30), f = 1 / J. A cost that is not finite, or negative, gets no share
// of the selection (the elite still keeps the best individual); a zero cost gets an
// infinite one.
inline double Fitness(double cost) {
  return std::isfinite(cost) && cost >= 0.0 ? 1.0 / cost : 0.0;
}

// p_m(t) = p_m0 - (p_m0 - p_mT) t / T, the adaptive mutation probability of the paper's
// step 6 (0.1 - 0.099 t / T), for the breeding after generation t of T.
inline double MutationProbability(const GeneticAlgorithm::Options& options, int t) {
  return options.mutation_start -
         (options.mutation_start - options.mutation_end) * t / options.generations;
}

// A problem's genes as the operators see them: gene j's cost term, its bounds in search
// coordinates, and where in an individual's row that coordinate lies. An individual's
// first `dimension` values are the point the cost reads; a gene on the linear scale is
// its own search coordinate, while one on the log scale (BoxProblem::log_scale) holds
// exp of its coordinate, kept among the `log_genes` values after the point, so that
// only a mutation pays for an exp and the cost reads the point where it lies.
struct GeneLayout {
  int dimension = 0;
  int log_genes = 0;
  std::vector<int> block_of;         // dimension
  std::vector<double> lower, upper;  // dimension, search coordinates
  std::vector<int> slot;             // dimension: j, or dimension + k for log gene k
  std::vector<int> log_gene;         // log_genes, increasing: the gene of log gene k

  GeneLayout() = default;
  // Bounds of the point x, each gene's term, and which genes move on the log scale
  // (empty: none), whose bounds must then be positive.
  GeneLayout(const std::vector<double>& point_lower, const std::vector<double>& point_upper,
             std::vector<int> block_of, const std::vector<bool>& log_scale = {});
  // Sets gene j of `row` to search coordinate z, and the point's value with it.
  void Set(int j, double z, double* row) const {
    row[slot[j]] = z;
    if (slot[j] != j) row[j] = std::exp(z);
  }
};

// One subpopulation: `size` individuals of `dimension` genes, the cost terms of each
// (`blocks` per individual, NaN until evaluated) and their sum, its cost. An
// individual's point, the search coordinates of its `log_genes` log-scale genes (see
// GeneLayout) and its terms lie in one row, padded to whole chunks of kChunk values, so
// that copying an individual is a few vector moves rather than a library call. Its
// genes number fewer than 2^32 (the constructor throws std::length_error otherwise), so
// that 32 bits index them.
struct Population {
  static constexpr int kChunk = 4;
  int size = 0;
  int dimension = 0;
  int log_genes = 0;
  int blocks = 1;
  int stride = 0;  // values per row: the point, the log genes' coordinates, terms, padding
  std::vector<double> rows;   // size x stride
  std::vector<double> costs;  // size

  Population() = default;
  Population(int size, int dimension, int blocks, int log_genes = 0);
  // The point individual i stands for, `dimension` values, followed by its log genes'
  // search coordinates.
  double* Genes(int i) { return rows.data() + static_cast<std::size_t>(i) * stride; }
  const double* Genes(int i) const {
    return rows.data() + static_cast<std::size_t>(i) * stride;
  }
  double* Terms(int i) { return Genes(i) + dimension + log_genes; }
  const double* Terms(int i) const { return Genes(i) + dimension + log_genes; }
  int Best() const;   // index of the lowest cost, the first of equals
  int Worst() const;  // index of the highest cost, the first of equals
  // Copies individual `from` of `source` (genes, terms, cost) into slot `to`.
  void CopyFrom(const Population& source, int from, int to);
};

// Stochastic universal sampling on the fitness of eq. (30): `count` equally spaced
// pointers over the cumulative fitness with one random offset, so that individual i is
// chosen either floor or ceil of count f_i / sum f times. The chosen indices are then
// shuffled into a random mating order. If no individual has a positive fitness, all get
// an equal share; if some have an infinite one (zero cost), they share all.
void SelectParents(const std::vector<double>& costs, int count, Rng& rng,
                   std::vector<int>* parents);

// Uniform crossover of the rows of two individuals: each gene swapped with probability
// 1/2 (a log gene's coordinate with its value). For each cost term b, bit b of the bit
// sets `swapped` and `kept` (64 terms per word, zeroed by the caller) is set when a gene
// of b whose value differs between the mates moved, or stayed, so the caller knows
// which terms are now a mix of both parents.
void UniformCrossover(double* a, double* b, const GeneLayout& genes, Rng& rng,
                      std::uint64_t* swapped, std::uint64_t* kept);

// Crossover of the consecutive pairs (1, 2), (3, 4), ... of `population`, each with
// probability p_c (slot 0, the elite, is left alone). A term a child now holds whole from
// one parent keeps that parent's value; a mixed one becomes NaN, to be evaluated.
void CrossPairs(double p_c, const GeneLayout& genes, Rng& rng, Population* population);

// One gene's mutation: a uniform step in (-1, 1) x (upper - lower) x scale, reflected at
// the bound it crosses.
double MutateGene(double gene, double lower, double upper, double scale, double step);

// Mutation of every gene of individuals 1 .. size - 1 (not the elite) with probability
// p_m, in search coordinates (a log gene's value follows as the exp of its new
// coordinate). kDecades scales a step by 10^-k with k uniform in {0, ..., 7}; kUniform
// uses the whole range. The genes to mutate are found by geometric skips, one random
// draw per mutation rather than one per gene; a mutated gene's cost term becomes NaN.
void Mutate(double p_m, GeneticAlgorithm::MutationStep step, const GeneLayout& genes,
            Rng& rng, Population* population);

// The next generation of `parents` into `children` (same shape): the best parent passes
// unchanged into slot 0 (elitism), the other size - 1 slots are filled by SelectParents,
// then CrossPairs and Mutate.
void Breed(const GeneticAlgorithm::Options& options, double p_m, const GeneLayout& genes,
           Rng& rng, const Population& parents, Population* children);

// Migration around a ring, in two steps so that each island can take part as soon as
// it and its neighbour are ready: every island sends a copy of its best individual (a
// population of one) to the next island (k to k + 1, the last to the first), which puts
// it in place of its own worst. An island picks its emigrant before it takes one in.
Population Emigrant(const Population& island);
void Immigrate(const Population& migrant, Population* island);

}  // namespace frictune::internal
