#include "genetic_operators.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace frictune::internal {
namespace {

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// Mutation step scales relative to a variable's range: eight decades.
constexpr double kStepScales[8] = {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7};

// `size`, once its individuals' genes are known to number fewer than 2^32.
int CheckedSize(int size, int dimension) {
  if (static_cast<std::uint64_t>(size) * static_cast<std::uint64_t>(dimension) >
      std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("a population of " + std::to_string(size) + " individuals of " +
                            std::to_string(dimension) + " genes holds 2^32 genes or more");
  }
  return size;
}

// Swaps *a and *b when `mask` is all ones (and keeps them when it is zero), by masked
// XOR of their bit patterns; returns the XOR of the patterns, zero when they were equal.
std::uint64_t SwapWhere(std::uint64_t mask, double* a, double* b) {
  std::uint64_t x, y;
  std::memcpy(&x, a, sizeof x);
  std::memcpy(&y, b, sizeof y);
  const std::uint64_t differ = x ^ y;
  x ^= differ & mask;
  y ^= differ & mask;
  std::memcpy(a, &x, sizeof x);
  std::memcpy(b, &y, sizeof y);
  return differ;
}

}  // namespace

GeneLayout::GeneLayout(const std::vector<double>& point_lower,
                       const std::vector<double>& point_upper, std::vector<int> block_of,
                       const std::vector<bool>& log_scale)
    : dimension(static_cast<int>(point_lower.size())),
      block_of(std::move(block_of)),
      lower(ToSearchCoordinates(point_lower, log_scale)),
      upper(ToSearchCoordinates(point_upper, log_scale)),
      slot(dimension) {
  for (int j = 0; j < dimension; ++j) {
    const bool log = !log_scale.empty() && log_scale[j];
    slot[j] = log ? dimension + log_genes++ : j;
    if (log) log_gene.push_back(j);
  }
}

Population::Population(int size, int dimension, int blocks, int log_genes)
    : size(CheckedSize(size, dimension)),
      dimension(dimension),
      log_genes(log_genes),
      blocks(blocks),
      stride((dimension + log_genes + blocks + kChunk - 1) / kChunk * kChunk),
      rows(static_cast<std::size_t>(size) * stride, 0.0),
      costs(size, std::numeric_limits<double>::infinity()) {
  for (int i = 0; i < size; ++i) std::fill_n(Terms(i), blocks, kUnknown);
}

int Population::Best() const {
  return static_cast<int>(std::min_element(costs.begin(), costs.end()) - costs.begin());
}

int Population::Worst() const {
  return static_cast<int>(std::max_element(costs.begin(), costs.end()) - costs.begin());
}

void Population::CopyFrom(const Population& source, int from, int to) {
  const double* row = source.Genes(from);
  double* copy = Genes(to);
  // Chunks of a size known at compile time, which the compiler turns into vector moves;
  // one copy of the whole row would call memmove, which costs more than the row.
  for (int c = 0; c < stride; c += kChunk) {
    std::memcpy(copy + c, row + c, kChunk * sizeof(double));
  }
  costs[to] = source.costs[from];
}

void SelectParents(const std::vector<double>& costs, int count, Rng& rng,
                   std::vector<int>* parents) {
  const int size = static_cast<int>(costs.size());
  thread_local std::vector<double> cumulative;  // scratch, kept to spare an allocation
  cumulative.resize(size);
  // The fitnesses first, a loop without a carried dependency that the compiler turns
  // into vector divisions, then their running sum in order.
  double* sums = cumulative.data();
  for (int i = 0; i < size; ++i) sums[i] = Fitness(costs[i]);
  bool any_infinite = false;
  double total = 0.0;
  for (int i = 0; i < size; ++i) {
    any_infinite |= std::isinf(sums[i]);
    total += sums[i];
    sums[i] = total;
  }
  if (any_infinite) {  // zero costs share everything
    total = 0.0;
    for (int i = 0; i < size; ++i) {
      total += std::isinf(Fitness(costs[i]));
      cumulative[i] = total;
    }
  }
  if (!(total > 0.0)) {
    for (int i = 0; i < size; ++i) cumulative[i] = i + 1.0;
    total = size;
  }
  const double spacing = total / count;
  double pointer = UnitDraw(rng) * spacing;
  parents->resize(count);
  int* chosen = parents->data();
  int i = 0;
  for (int k = 0; k < count; ++k) {
    while (i < size - 1 && cumulative[i] <= pointer) ++i;
    chosen[k] = i;
    pointer += spacing;
  }
  // Fisher-Yates.
  for (int k = count - 1; k > 0; --k) {
    std::swap((*parents)[k], (*parents)[IndexDraw(rng, static_cast<std::uint32_t>(k + 1))]);
  }
}

void UniformCrossover(double* a, double* b, const GeneLayout& genes, Rng& rng,
                      std::uint64_t* swapped, std::uint64_t* kept) {
  const int* block_of = genes.block_of.data();
  const int d = genes.dimension;
  // The first 64 terms' bits stay in registers; a problem has rarely more.
  std::uint64_t swapped_low = 0, kept_low = 0;
  int k = 0;  // the next log gene
  for (int first = 0; first < d; first += 64) {
    const std::uint64_t coins = rng();  // one for each of the next 64 genes
    const int end = std::min(d, first + 64);
    std::uint64_t bits = coins;
    for (int j = first; j < end; ++j, bits >>= 1) {
      // Swap by masks rather than a branch: the coin is unpredictable, and a branch on
      // it would stall the pipeline at every other gene.
      const std::uint64_t mask = 0 - (bits & 1u);
      const std::uint64_t differ = SwapWhere(mask, &a[j], &b[j]);
      const int block = block_of[j];
      const std::uint64_t moved = (differ & mask) != 0;
      const std::uint64_t stayed = (differ & ~mask) != 0;
      if (block < 64) {
        swapped_low |= moved << block;
        kept_low |= stayed << block;
      } else {
        swapped[block / 64] |= moved << (block % 64);
        kept[block / 64] |= stayed << (block % 64);
      }
    }
    // Each log gene's search coordinate goes with its value, by its value's coin.
    for (; k < genes.log_genes && genes.log_gene[k] < end; ++k) {
      SwapWhere(0 - ((coins >> (genes.log_gene[k] - first)) & 1u), &a[d + k], &b[d + k]);
    }
  }
  swapped[0] |= swapped_low;
  kept[0] |= kept_low;
}

void CrossPairs(double p_c, const GeneLayout& genes, Rng& rng, Population* population) {
  const int blocks = population->blocks;
  const int words = (blocks + 63) / 64;
  std::uint64_t swapped_one = 0, kept_one = 0;
  std::vector<std::uint64_t> swapped_many, kept_many;
  if (words > 1) {
    swapped_many.resize(words);
    kept_many.resize(words);
  }
  std::uint64_t* swapped = words > 1 ? swapped_many.data() : &swapped_one;
  std::uint64_t* kept = words > 1 ? kept_many.data() : &kept_one;
  std::uint64_t unknown;
  std::memcpy(&unknown, &kUnknown, sizeof unknown);
  for (int k = 1; k + 1 < population->size; k += 2) {
    if (UnitDraw(rng) >= p_c) continue;
    std::fill_n(swapped, words, 0);
    std::fill_n(kept, words, 0);
    UniformCrossover(population->Genes(k), population->Genes(k + 1), genes, rng, swapped,
                     kept);
    double* terms_a = population->Terms(k);
    double* terms_b = population->Terms(k + 1);
    // Each term as in its own parent (no gene of it moved), as in the other parent
    // (swapped whole) or a mix of both (unknown), by masks rather than branches: which
    // one it is depends on the coins.
    for (int block = 0; block < blocks; ++block) {
      const std::uint64_t moved = 0 - ((swapped[block / 64] >> (block % 64)) & 1u);
      const std::uint64_t mixed = moved & (0 - ((kept[block / 64] >> (block % 64)) & 1u));
      std::uint64_t x, y;
      std::memcpy(&x, &terms_a[block], sizeof x);
      std::memcpy(&y, &terms_b[block], sizeof y);
      const std::uint64_t difference = (x ^ y) & moved & ~mixed;
      x = ((x ^ difference) & ~mixed) | (unknown & mixed);
      y = ((y ^ difference) & ~mixed) | (unknown & mixed);
      std::memcpy(&terms_a[block], &x, sizeof x);
      std::memcpy(&terms_b[block], &y, sizeof y);
    }
  }
}

double MutateGene(double gene, double lower, double upper, double scale, double step) {
  double value = gene + (upper - lower) * scale * step;
  // The reflection at a bound crossed, by max and min rather than an unpredictable
  // branch: 2 lower - value exceeds value exactly when value < lower (and rounding keeps
  // that order), so the max is the reflection then and value otherwise; likewise the min
  // at the upper bound.
  value = std::max(value, 2.0 * lower - value);
  value = std::min(value, 2.0 * upper - value);
  // A step of at most the whole range needs one reflection; the clamp only absorbs
  // rounding at the bounds.
  return std::clamp(value, lower, upper);
}

void Mutate(double p_m, GeneticAlgorithm::MutationStep step, const GeneLayout& genes,
            Rng& rng, Population* population) {
  if (p_m <= 0.0) return;
  // Genes are numbered in 32 bits (a population holds fewer than 2^32, see Population),
  // whose division is cheaper than a 64-bit one.
  const std::uint32_t d = static_cast<std::uint32_t>(population->dimension);
  const std::uint32_t count = static_cast<std::uint32_t>(population->size - 1) * d;
  const double log_keep = std::log1p(-std::min(p_m, 1.0 - 1e-12));
  // A mutated log gene's value, the exp of its new coordinate, is set after the walk
  // through the genes, a few at a time: a branch on each random gene's scale would
  // mispredict and throw away the next skips computed ahead.
  struct LogValue {
    double* value;
    const double* coordinate;
  };
  constexpr int kPending = 64;
  LogValue pending[kPending];
  int waiting = 0;
  auto set_values = [&pending, &waiting] {
    for (int n = 0; n < waiting; ++n) *pending[n].value = std::exp(*pending[n].coordinate);
    waiting = 0;
  };
  // `next` is the first gene not yet passed; each mutation skips a geometric number of
  // genes, compared as a double before any conversion, so that the skip of a tiny p_m,
  // beyond every integer type, ends the loop.
  for (std::uint32_t next = 0;;) {
    const double skip = std::floor(std::log1p(-UnitDraw(rng)) / log_keep);
    if (skip >= static_cast<double>(count - next)) break;
    const std::uint32_t g = next + static_cast<std::uint32_t>(skip);
    next = g + 1;
    const int i = 1 + static_cast<int>(g / d);
    const int j = static_cast<int>(g % d);
    double* x = population->Genes(i);
    population->Terms(i)[genes.block_of[j]] = kUnknown;
    // One 64-bit draw gives the decade (top three bits) and the step in [-1, 1) (53 low
    // bits).
    const std::uint64_t draw = rng();
    const double uniform = static_cast<double>(draw & ((1ull << 53) - 1)) * 0x1p-52 - 1.0;
    const double scale =
        step == GeneticAlgorithm::MutationStep::kDecades ? kStepScales[draw >> 61] : 1.0;
    const int slot = genes.slot[j];
    x[slot] = MutateGene(x[slot], genes.lower[j], genes.upper[j], scale, uniform);
    pending[waiting] = {x + j, x + slot};
    waiting += slot != j;
    if (waiting == kPending) set_values();
  }
  set_values();
}

void Breed(const GeneticAlgorithm::Options& options, double p_m, const GeneLayout& genes,
           Rng& rng, const Population& parents, Population* children) {
  children->CopyFrom(parents, parents.Best(), 0);
  thread_local std::vector<int> chosen;  // scratch, kept to spare an allocation
  SelectParents(parents.costs, parents.size - 1, rng, &chosen);
  for (int k = 0; k + 1 < parents.size; ++k) children->CopyFrom(parents, chosen[k], k + 1);
  CrossPairs(options.crossover_probability, genes, rng, children);
  Mutate(p_m, options.mutation_step, genes, rng, children);
}

Population Emigrant(const Population& island) {
  Population migrant(1, island.dimension, island.blocks, island.log_genes);
  migrant.CopyFrom(island, island.Best(), 0);
  return migrant;
}

void Immigrate(const Population& migrant, Population* island) {
  island->CopyFrom(migrant, 0, island->Worst());
}

}  // namespace frictune::internal
