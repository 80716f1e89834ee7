#include "mersenne_twister.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>

// The engine against std::mt19937_64, which the standard defines output for output: the
// same seeds must give the same stream, across several regenerations of the state.

namespace frictune::internal {
namespace {

constexpr int kDraws = 5 * 312 + 7;

TEST(MersenneTwister64, GivesTheStandardsTenThousandthOutput) {
  // [rand.predef]: the 10000th consecutive output of a default-constructed mt19937_64.
  MersenneTwister64 engine;
  for (int i = 1; i < 10000; ++i) engine();
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(MersenneTwister64, MatchesStdMt19937_64ForIntegerSeeds) {
  for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{5489},
                             std::uint64_t{0xffffffffffffffff}}) {
    MersenneTwister64 engine(seed);
    std::mt19937_64 reference(seed);
    for (int i = 0; i < kDraws; ++i) ASSERT_EQ(engine(), reference()) << seed << ", " << i;
    engine.seed(seed + 7);
    reference.seed(seed + 7);
    for (int i = 0; i < kDraws; ++i) ASSERT_EQ(engine(), reference()) << seed << ", " << i;
  }
}

TEST(MersenneTwister64, MatchesStdMt19937_64ForSeedSequences) {
  // As the GA seeds its islands: the seed's two halves and the island's index.
  for (std::uint32_t island = 0; island < 4; ++island) {
    std::seed_seq sequence{1u, 0u, island};
    MersenneTwister64 engine;
    engine.seed(sequence);
    std::mt19937_64 reference;
    reference.seed(sequence);
    for (int i = 0; i < kDraws; ++i) ASSERT_EQ(engine(), reference()) << island << ", " << i;
  }
}

// A seed sequence of zeros only: the standard then sets the state's first value to 2^63,
// since an all-zero state would give zeros for ever.
struct ZeroSequence {
  using result_type = std::uint32_t;
  template <typename Iterator>
  void generate(Iterator begin, Iterator end) {
    for (; begin != end; ++begin) *begin = 0;
  }
};

TEST(MersenneTwister64, ReplacesAnAllZeroStateAsTheStandardSays) {
  ZeroSequence zeros;
  MersenneTwister64 engine;
  engine.seed(zeros);
  std::mt19937_64 reference;
  reference.seed(zeros);
  bool nonzero = false;
  for (int i = 0; i < kDraws; ++i) {
    const std::uint64_t value = engine();
    ASSERT_EQ(value, reference()) << i;
    nonzero = nonzero || value != 0;
  }
  EXPECT_TRUE(nonzero);
}

}  // namespace
}  // namespace frictune::internal
