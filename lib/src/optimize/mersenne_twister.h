#pragma once

// The 64-bit Mersenne Twister of the C++ standard ([rand.eng.mers], std::mt19937_64),
// output for output, for the GA's random streams. The standard fixes its algorithm and its
// seeding, so the outputs are those of std::mt19937_64 with the same seed in every
// standard library; what differs is when the work is done. std::mt19937_64 tempers each
// output when it is drawn, a chain of a dozen dependent operations at every draw; this
// engine tempers a whole state's outputs at once when it regenerates the state, in a loop
// the compiler turns into vector operations, so that a draw is an index check and a
// load. The GA makes about 8 million draws a run.

#include <cstdint>
#include <limits>

namespace frictune::internal {

class MersenneTwister64 {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return std::numeric_limits<result_type>::max(); }
  static constexpr result_type default_seed = 5489u;

  explicit MersenneTwister64(result_type value = default_seed) { seed(value); }

  // The standard's seeding by one integer.
  void seed(result_type value) {
    state_[0] = value;
    for (int i = 1; i < kSize; ++i) {
      state_[i] = kInitMultiplier * (state_[i - 1] ^ (state_[i - 1] >> 62)) +
                  static_cast<result_type>(i);
    }
    next_ = kSize;
  }

  // The standard's seeding by a seed sequence (std::seed_seq): two 32-bit words a value.
  template <typename SeedSequence>
  void seed(SeedSequence& sequence) {
    std::uint32_t words[2 * kSize];
    sequence.generate(words, words + 2 * kSize);
    bool zero = true;
    for (int i = 0; i < kSize; ++i) {
      state_[i] = words[2 * i] | static_cast<result_type>(words[2 * i + 1]) << 32;
      zero = zero && (i == 0 ? (state_[0] & kUpperMask) == 0 : state_[i] == 0);
    }
    if (zero) state_[0] = result_type{1} << 63;  // an all-zero state would stay zero
    next_ = kSize;
  }

  result_type operator()() {
    if (next_ == kSize) Regenerate();
    return outputs_[next_++];
  }

 private:
  static constexpr int kSize = 312;   // n
  static constexpr int kShift = 156;  // m
  static constexpr result_type kUpperMask = ~result_type{0} << 31;  // the top w - r bits
  static constexpr result_type kLowerMask = ~kUpperMask;
  static constexpr result_type kMatrix = 0xb5026f5aa96619e9ULL;          // a
  static constexpr result_type kInitMultiplier = 6364136223846793005ULL;  // f

  static result_type Twist(result_type upper, result_type lower, result_type shifted) {
    const result_type y = (upper & kUpperMask) | (lower & kLowerMask);
    return shifted ^ (y >> 1) ^ ((y & 1) ? kMatrix : 0);
  }

  // The next n values of the state, then their tempered outputs. Out of line: it runs
  // once every n draws, and inlined at every draw it would crowd the callers' loops.
  __attribute__((noinline)) void Regenerate() {
    for (int i = 0; i < kSize - kShift; ++i) {
      state_[i] = Twist(state_[i], state_[i + 1], state_[i + kShift]);
    }
    for (int i = kSize - kShift; i < kSize - 1; ++i) {
      state_[i] = Twist(state_[i], state_[i + 1], state_[i + kShift - kSize]);
    }
    state_[kSize - 1] = Twist(state_[kSize - 1], state_[0], state_[kShift - 1]);
    for (int i = 0; i < kSize; ++i) {
      result_type z = state_[i];
      z ^= (z >> 29) & 0x5555555555555555ULL;  // u, d
      z ^= (z << 17) & 0x71d67fffeda60000ULL;  // s, b
      z ^= (z << 37) & 0xfff7eee000000000ULL;  // t, c
      z ^= z >> 43;                            // l
      outputs_[i] = z;
    }
    next_ = 0;
  }

  result_type state_[kSize];
  result_type outputs_[kSize];
  int next_ = kSize;
};

}  // namespace frictune::internal
