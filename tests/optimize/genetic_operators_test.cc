#include "genetic_operators.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

// Each operator against its definition. Rates are checked over enough draws that the
// tolerance is 4 to 6 standard deviations of the estimate (computed beside each check):
// a correct operator would fail in fewer than 1 of 10^4 random streams (and the streams
// here are seeded), while one that is 5 to 10 % off in rate fails.

namespace frictune::internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(GeneticOperators, FitnessIsEquation30) {
  EXPECT_DOUBLE_EQ(Fitness(0.25), 4.0);
  EXPECT_EQ(Fitness(0.0), kInf);
  EXPECT_EQ(Fitness(kInf), 0.0);
  EXPECT_EQ(Fitness(std::nan("")), 0.0);
  EXPECT_EQ(Fitness(-1.0), 0.0);
}

// M, T, p_c and the p_m schedule of section 3.3.
void ExpectThePapersSizesAndRates(const GeneticAlgorithm::Options& options) {
  EXPECT_EQ(options.population, 300);
  EXPECT_EQ(options.generations, 10000);
  EXPECT_EQ(options.crossover_probability, 0.9);
  EXPECT_EQ(options.mutation_start, 0.1);
  EXPECT_EQ(options.mutation_end, 0.001);
}

TEST(GeneticOperators, DefaultsArePinned) {
  const GeneticAlgorithm::Options options;
  ExpectThePapersSizesAndRates(options);
  EXPECT_EQ(options.islands, 4);
  EXPECT_EQ(options.migration_interval, 500);
  EXPECT_EQ(options.mutation_step, GeneticAlgorithm::MutationStep::kDecades);

  const GeneticAlgorithm::Options paper = GeneticAlgorithm::Paper();
  ExpectThePapersSizesAndRates(paper);
  EXPECT_EQ(paper.islands, 1);
  EXPECT_EQ(paper.mutation_step, GeneticAlgorithm::MutationStep::kUniform);
}

TEST(GeneticOperators, MutationProbabilityFollowsThePapersSchedule) {
  const GeneticAlgorithm::Options options;  // p_m = 0.1 - 0.099 t / T, T = 10000
  EXPECT_DOUBLE_EQ(MutationProbability(options, 0), 0.1);
  EXPECT_DOUBLE_EQ(MutationProbability(options, 5000), 0.1 - 0.099 * 0.5);
  EXPECT_DOUBLE_EQ(MutationProbability(options, 9999), 0.1 - 0.099 * 0.9999);
  EXPECT_DOUBLE_EQ(MutationProbability(options, 10000), 0.001);
}

// Stochastic universal sampling gives individual i floor or ceil of its expected count
// e_i = count f_i / sum f in every draw, never more or fewer, and e_i on average.
TEST(GeneticOperators, SelectionFollowsFitnessWithinOneCopy) {
  const std::vector<double> costs = {1.0, 2.0, 4.0, 8.0, 16.0};
  const int count = 4;  // as in Breed: size - 1 slots besides the elite
  double total = 0.0;
  for (double c : costs) total += 1.0 / c;
  Rng rng(5);
  const int trials = 20000;
  std::vector<double> mean(costs.size(), 0.0);
  int first_is_best = 0;
  std::vector<int> parents;
  for (int trial = 0; trial < trials; ++trial) {
    SelectParents(costs, count, rng, &parents);
    ASSERT_EQ(parents.size(), static_cast<std::size_t>(count));
    std::vector<int> chosen(costs.size(), 0);
    for (int p : parents) ++chosen[p];
    for (std::size_t i = 0; i < costs.size(); ++i) {
      const double expected = count / costs[i] / total;
      ASSERT_GE(chosen[i], std::floor(expected)) << "individual " << i;
      ASSERT_LE(chosen[i], std::ceil(expected)) << "individual " << i;
      mean[i] += chosen[i] / static_cast<double>(trials);
    }
    first_is_best += parents[0] == 0;
  }
  // Each count is a two-point variable, sd <= 0.5 per draw: 0.5 / sqrt(20000) = 0.0035.
  for (std::size_t i = 0; i < costs.size(); ++i) {
    EXPECT_NEAR(mean[i], count / costs[i] / total, 0.02) << "individual " << i;
  }
  // The mating order is shuffled: the best comes first in e_0 / count of the draws
  // (sd 0.0035), not always.
  EXPECT_NEAR(first_is_best / static_cast<double>(trials), 1.0 / total, 0.02);
}

TEST(GeneticOperators, SelectionIgnoresUnusableCostsAndFavoursZeroCosts) {
  Rng rng(6);
  std::vector<int> parents;
  SelectParents({1.0, kInf, std::nan(""), 1.0}, 100, rng, &parents);
  for (int p : parents) EXPECT_TRUE(p == 0 || p == 3) << p;
  SelectParents({kInf, kInf, kInf, kInf}, 100, rng, &parents);
  std::vector<int> chosen(4, 0);
  for (int p : parents) ++chosen[p];
  EXPECT_EQ(chosen, (std::vector<int>{25, 25, 25, 25}));
  SelectParents({3.0, 0.0, 1.0}, 10, rng, &parents);
  EXPECT_EQ(parents, std::vector<int>(10, 1));
}

// The genes of a problem on [0, 1]^d, on the linear scale, gene j in term block_of[j].
GeneLayout UnitGenes(const std::vector<int>& block_of) {
  const std::vector<double> lower(block_of.size(), 0.0), upper(block_of.size(), 1.0);
  return GeneLayout(lower, upper, block_of);
}

// A population in which every gene of every individual differs from every other.
Population DistinctPopulation(int size, int dimension, int blocks) {
  Population population(size, dimension, blocks);
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < dimension; ++j) population.Genes(i)[j] = i + j / 100.0;
    for (int b = 0; b < blocks; ++b) population.Terms(i)[b] = i;
  }
  return population;
}

// Per pair: crossed with probability p_c, then each of the 8 genes swapped with
// probability 1/2, so the share of genes exchanged is p_c / 2.
double ExchangedShare(double p_c, double* crossed_pairs) {
  const int pairs = 5000;
  const int d = 8;
  const std::vector<int> block_of(d, 0);
  Population population = DistinctPopulation(2 * pairs + 1, d, 1);
  const Population before = population;
  Rng rng(7);
  CrossPairs(p_c, UnitGenes(block_of), rng, &population);
  for (int j = 0; j < d; ++j) EXPECT_EQ(population.Genes(0)[j], before.Genes(0)[j]);
  int exchanged = 0;
  int crossed = 0;
  for (int k = 1; k < population.size; k += 2) {
    int here = 0;
    for (int j = 0; j < d; ++j) {
      const bool swapped = population.Genes(k)[j] == before.Genes(k + 1)[j];
      EXPECT_EQ(population.Genes(k + 1)[j], swapped ? before.Genes(k)[j] : before.Genes(k + 1)[j]);
      here += swapped;
    }
    exchanged += here;
    crossed += here > 0;
  }
  *crossed_pairs = crossed / static_cast<double>(pairs);
  return exchanged / static_cast<double>(pairs * d);
}

TEST(GeneticOperators, UniformCrossoverExchangesGenesAtHalfTheCrossoverRate) {
  // Genes exchanged per pair X = C B, C ~ Bernoulli(p_c), B ~ Binomial(8, 1/2):
  // var X = 18 p_c - 16 p_c^2 = 3.24 at p_c = 0.9, so the share over 5000 pairs has
  // sd sqrt(3.24 / 5000) / 8 = 0.0032.
  double crossed = 0.0;
  EXPECT_NEAR(ExchangedShare(0.9, &crossed), 0.45, 0.015);
  // A crossed pair exchanges at least one gene with probability 1 - 2^-8 (sd 0.0042).
  EXPECT_NEAR(crossed, 0.9 * (1.0 - std::pow(0.5, 8)), 0.02);
  EXPECT_NEAR(ExchangedShare(1.0, &crossed), 0.5, 0.015);
  EXPECT_EQ(ExchangedShare(0.0, &crossed), 0.0);
}

TEST(GeneticOperators, CrossoverKeepsATermOnlyWhenItsGenesComeWholeFromOneParent) {
  // Two terms of one gene each, so each term is either kept, or swapped whole.
  const std::vector<int> block_of = {0, 1};
  Population population = DistinctPopulation(3, 2, 2);
  Rng rng(8);
  int swapped_terms = 0;
  for (int trial = 0; trial < 50; ++trial) {
    Population crossed = population;
    CrossPairs(1.0, UnitGenes(block_of), rng, &crossed);
    for (int b = 0; b < 2; ++b) {
      const bool swapped = crossed.Genes(1)[b] == population.Genes(2)[b];
      EXPECT_EQ(crossed.Terms(1)[b], swapped ? 2.0 : 1.0);
      EXPECT_EQ(crossed.Terms(2)[b], swapped ? 1.0 : 2.0);
      swapped_terms += swapped;
    }
  }
  EXPECT_GT(swapped_terms, 0);
  // One term of two genes: a mix of both parents is unknown.
  const std::vector<int> one_term = {0, 0};
  Population mixed = DistinctPopulation(3, 2, 1);
  for (int trial = 0; trial < 50; ++trial) {
    Population crossed = mixed;
    CrossPairs(1.0, UnitGenes(one_term), rng, &crossed);
    const bool first = crossed.Genes(1)[0] == mixed.Genes(2)[0];
    const bool second = crossed.Genes(1)[1] == mixed.Genes(2)[1];
    if (first != second) {
      EXPECT_TRUE(std::isnan(crossed.Terms(1)[0]));
      EXPECT_TRUE(std::isnan(crossed.Terms(2)[0]));
    } else {
      EXPECT_EQ(crossed.Terms(1)[0], first ? 2.0 : 1.0);
    }
  }
}

TEST(GeneticOperators, CrossoverTracksMoreThan64Terms) {
  // One gene per term, 70 terms: the bit sets span two words.
  const int d = 70;
  std::vector<int> block_of(d);
  for (int j = 0; j < d; ++j) block_of[j] = j;
  const Population before = DistinctPopulation(3, d, d);
  Population crossed = before;
  Rng rng(11);
  CrossPairs(1.0, UnitGenes(block_of), rng, &crossed);
  int swapped_beyond_64 = 0;
  for (int j = 0; j < d; ++j) {
    const bool swapped = crossed.Genes(1)[j] == before.Genes(2)[j];
    EXPECT_EQ(crossed.Terms(1)[j], swapped ? 2.0 : 1.0) << j;
    swapped_beyond_64 += swapped && j >= 64;
  }
  EXPECT_GT(swapped_beyond_64, 0);
}

TEST(GeneticOperators, ALogGeneHoldsTheExpOfItsCoordinateThroughBreeding) {
  // Gene 1 on the log scale: its coordinate lies after the point, in [ln 1e-3, ln 10],
  // and the point holds its exp, which crossover must move with the coordinate and
  // mutation must recompute.
  const std::vector<bool> log_scale = {false, true, false};
  const GeneLayout genes({0.0, 1e-3, 0.0}, {1.0, 10.0, 1.0}, {0, 0, 1}, log_scale);
  EXPECT_EQ(genes.log_genes, 1);
  EXPECT_EQ(genes.slot, (std::vector<int>{0, 3, 2}));
  EXPECT_EQ(genes.lower[1], std::log(1e-3));
  EXPECT_EQ(genes.upper[1], std::log(10.0));
  const int size = 41;
  Population population(size, 3, 2, genes.log_genes);
  EXPECT_EQ(population.Terms(0), population.Genes(0) + 4);
  for (int i = 0; i < size; ++i) {
    for (int j = 0; j < 3; ++j) {
      genes.Set(j, genes.lower[j] + (i + 1.0) / (size + 1) * (genes.upper[j] - genes.lower[j]),
                population.Genes(i));
    }
  }
  Rng rng(13);
  int mutated = 0;
  for (int round = 0; round < 200; ++round) {
    CrossPairs(1.0, genes, rng, &population);
    const Population crossed = population;
    Mutate(0.2, GeneticAlgorithm::MutationStep::kDecades, genes, rng, &population);
    for (int i = 0; i < size; ++i) {
      const double* row = population.Genes(i);
      ASSERT_EQ(row[1], std::exp(row[3])) << "round " << round << ", individual " << i;
      EXPECT_GE(row[3], genes.lower[1]);
      EXPECT_LE(row[3], genes.upper[1]);
      mutated += row[3] != crossed.Genes(i)[3];
    }
  }
  EXPECT_GT(mutated, 200 * (size - 1) * 0.1);
}

TEST(GeneticOperators, MutatedGenesAreReflectedIntoTheBox) {
  EXPECT_DOUBLE_EQ(MutateGene(0.9, 0.0, 1.0, 1.0, 0.3), 0.8);
  EXPECT_DOUBLE_EQ(MutateGene(0.1, 0.0, 1.0, 1.0, -0.5), 0.4);
  EXPECT_DOUBLE_EQ(MutateGene(0.5, 0.0, 10.0, 0.1, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(MutateGene(0.0, 0.0, 1.0, 1.0, -1.0), 1.0);
  // Inside the box, on a bound, and through both bounds of a box off zero.
  EXPECT_EQ(MutateGene(0.25, 0.0, 1.0, 1.0, 0.5), 0.75);
  EXPECT_EQ(MutateGene(0.5, 0.0, 1.0, 1.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(MutateGene(-1.5, -2.0, -1.0, 0.5, -1.5), -1.75);
  EXPECT_DOUBLE_EQ(MutateGene(-1.5, -2.0, -1.0, 0.5, 1.5), -1.25);
}

struct MutationCount {
  double share = 0.0;        // of the genes mutated
  double small_steps = 0.0;  // share of mutations that moved by < 1e-3 of the range
};

// Mutates a population of genes at the middle of [0, 1] until about 20000 mutations
// are expected; the elite never moves.
MutationCount CountMutations(double p_m, GeneticAlgorithm::MutationStep step) {
  const int size = 1001;
  const int d = 8;
  const std::vector<int> block_of = {0, 0, 0, 0, 1, 1, 1, 1};
  const std::vector<double> lower(d, 0.0), upper(d, 1.0);
  const int calls = static_cast<int>(std::ceil(20000.0 / (p_m * (size - 1) * d)));
  Rng rng(9);
  std::int64_t mutated = 0;
  std::int64_t small = 0;
  for (int call = 0; call < calls; ++call) {
    Population population(size, d, 2);
    for (int i = 0; i < size; ++i) {
      std::fill_n(population.Genes(i), d, 0.5);
      std::fill_n(population.Terms(i), 2, 1.0);
    }
    Mutate(p_m, step, GeneLayout(lower, upper, block_of), rng, &population);
    for (int j = 0; j < d; ++j) EXPECT_EQ(population.Genes(0)[j], 0.5);
    for (int i = 1; i < size; ++i) {
      bool moved[2] = {false, false};
      for (int j = 0; j < d; ++j) {
        const double gene = population.Genes(i)[j];
        EXPECT_GE(gene, 0.0);
        EXPECT_LE(gene, 1.0);
        if (gene == 0.5) continue;
        ++mutated;
        small += std::abs(gene - 0.5) < 1e-3;
        moved[block_of[j]] = true;
      }
      for (int b = 0; b < 2; ++b) EXPECT_EQ(std::isnan(population.Terms(i)[b]), moved[b]);
    }
  }
  const double genes = static_cast<double>(calls) * (size - 1) * d;
  return {mutated / genes, small / static_cast<double>(mutated)};
}

TEST(GeneticOperators, MutationRateFollowsTheSchedule) {
  // The count is binomial with mean >= 20000, sd <= sqrt(20000) = 141: 5 sd is 3.5 %
  // of it, so a rate 5 % off (rounding the geometric skips instead of flooring) fails.
  const GeneticAlgorithm::Options options;
  for (int t : {0, 5000, 9999}) {
    const double p_m = MutationProbability(options, t);
    const MutationCount count = CountMutations(p_m, GeneticAlgorithm::MutationStep::kDecades);
    EXPECT_NEAR(count.share, p_m, 0.035 * p_m) << "t = " << t;
  }
  EXPECT_EQ(CountMutations(1.0, GeneticAlgorithm::MutationStep::kUniform).share, 1.0);
}

TEST(GeneticOperators, ATinyMutationProbabilityMutatesNothing) {
  // At p_m = 1e-300 a geometric skip is about 1e300 genes, beyond every integer type:
  // the mutation ends without moving a gene (a chance of 1e-297 here).
  Population population(11, 3, 1);
  for (int i = 0; i < 11; ++i) {
    std::fill_n(population.Genes(i), 3, 0.5);
    population.Terms(i)[0] = 1.0;
  }
  const Population before = population;
  const std::vector<int> block_of(3, 0);
  const std::vector<double> lower(3, 0.0), upper(3, 1.0);
  Rng rng(12);
  for (int call = 0; call < 100; ++call) {
    Mutate(1e-300, GeneticAlgorithm::MutationStep::kUniform, GeneLayout(lower, upper, block_of),
           rng, &population);
  }
  EXPECT_EQ(population.rows, before.rows);
}

TEST(GeneticOperators, APopulationOf2To32GenesIsRefused) {
  // 2^17 individuals of 2^15 genes; refused before anything is allocated.
  EXPECT_THROW(Population(1 << 17, 1 << 15, 1), std::length_error);
}

TEST(GeneticOperators, DecadeStepsReachSmallScalesAndUniformStepsDoNot) {
  // With steps |u| 10^-k, u uniform in (-1, 1), k uniform in {0..7}, a mutation moves by
  // less than 1e-3 with probability (1e-3 + 1e-2 + 1e-1 + 5) / 8 = 0.639 (sd 0.0034 over
  // 20000 mutations); with uniform steps over the range, about 0.002.
  EXPECT_NEAR(CountMutations(0.1, GeneticAlgorithm::MutationStep::kDecades).small_steps,
              5.111 / 8.0, 0.02);
  EXPECT_LT(CountMutations(0.1, GeneticAlgorithm::MutationStep::kUniform).small_steps, 0.01);
}

TEST(GeneticOperators, BreedingKeepsTheBestParentUnchanged) {
  // Every other child is crossed and has every gene mutated, so only elitism can carry
  // the best parent (index 3) over.
  const int size = 9;
  const int d = 3;
  const std::vector<int> block_of(d, 0);
  const std::vector<double> lower(d, -10.0), upper(d, 10.0);
  Population parents = DistinctPopulation(size, d, 1);
  parents.costs = {5, 4, 6, 0.5, 7, 8, 9, 3, 2};
  for (int i = 0; i < size; ++i) parents.Terms(i)[0] = parents.costs[i];
  GeneticAlgorithm::Options options;
  options.crossover_probability = 1.0;
  Rng rng(10);
  Population children(size, d, 1);
  Breed(options, 1.0, GeneLayout(lower, upper, block_of), rng, parents, &children);
  for (int j = 0; j < d; ++j) EXPECT_EQ(children.Genes(0)[j], parents.Genes(3)[j]);
  EXPECT_EQ(children.Terms(0)[0], 0.5);
  for (int i = 1; i < size; ++i) {
    for (int j = 0; j < d; ++j) EXPECT_NE(children.Genes(i)[j], parents.Genes(3)[j]);
    EXPECT_TRUE(std::isnan(children.Terms(i)[0]));
  }
}

TEST(GeneticOperators, MigrationMovesEachIslandsBestOverTheNextOnesWorst) {
  std::vector<Population> islands;
  const std::vector<std::vector<double>> costs = {{5, 1, 7, 3}, {2, 9, 4, 6}, {8, 0.5, 3, 10}};
  for (int k = 0; k < 3; ++k) {
    Population island = DistinctPopulation(4, 2, 1);
    island.costs = costs[k];
    for (int i = 0; i < 4; ++i) {
      island.Genes(i)[0] = 10 * k + i;  // island k, individual i
      island.Terms(i)[0] = costs[k][i];
    }
    islands.push_back(island);
  }
  std::vector<Population> emigrants;
  for (const Population& island : islands) emigrants.push_back(Emigrant(island));
  for (int k = 0; k < 3; ++k) Immigrate(emigrants[k], &islands[(k + 1) % 3]);
  // Island 0's best (1: cost 1) replaces island 1's worst (1: cost 9); island 1's own
  // best (0: cost 2), chosen before that, replaces island 2's worst (3: cost 10); island
  // 2's best (1: cost 0.5) replaces island 0's worst (2: cost 7).
  EXPECT_EQ(islands[1].Genes(1)[0], 1.0);
  EXPECT_EQ(islands[1].costs[1], 1.0);
  EXPECT_EQ(islands[1].Terms(1)[0], 1.0);
  EXPECT_EQ(islands[2].Genes(3)[0], 10.0);
  EXPECT_EQ(islands[2].costs[3], 2.0);
  EXPECT_EQ(islands[0].Genes(2)[0], 21.0);
  EXPECT_EQ(islands[0].costs[2], 0.5);
  // Nothing else moved.
  EXPECT_EQ(islands[0].costs, (std::vector<double>{5, 1, 0.5, 3}));
  EXPECT_EQ(islands[1].costs, (std::vector<double>{2, 1, 4, 6}));
  EXPECT_EQ(islands[2].costs, (std::vector<double>{8, 0.5, 3, 2}));
}

}  // namespace
}  // namespace frictune::internal
