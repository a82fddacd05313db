// The generator's words are exactly four pcg64_fast streams used round-robin, however they are drawn
// (one at a time, in fills of any size, across the 256-word blocks), and the AVX-512 block generator
// agrees with the scalar one. make_rng gives each (seed, run, stream) its own generator.
#include "random/random.hpp"

#include <gtest/gtest.h>
#include <pcg_random.hpp>

#include <array>
#include <cstdint>
#include <set>
#include <vector>

namespace {

using ergopark::random::make_rng;
using ergopark::random::Rng;

std::array<Rng::State, 4> some_states() {
  std::array<Rng::State, 4> states{};
  for (std::size_t i = 0; i < 4; ++i)
    states[i] = (static_cast<Rng::State>(0x9e3779b97f4a7c15ULL * (i + 1)) << 64) | (0x632be59bd9b4e019ULL + i);
  return states;
}

// The reference: four pcg64_fast engines, word i from engine i mod 4.
struct RoundRobin {
  explicit RoundRobin(const std::array<Rng::State, 4>& s)
      : engines{pcg64_fast(s[0]), pcg64_fast(s[1]), pcg64_fast(s[2]), pcg64_fast(s[3])} {}
  std::uint64_t operator()() { return engines[i++ % 4](); }
  std::array<pcg64_fast, 4> engines;
  std::size_t i = 0;
};

TEST(Rng, DrawsAndFillsOfAnySizeGivePcg64FastRoundRobin) {
  Rng rng(some_states());
  RoundRobin reference(some_states());
  // Sizes around the block of 256 and the vectors of 8, from odd offsets into the stream.
  for (const std::size_t n : {0UL, 1UL, 3UL, 7UL, 8UL, 9UL, 255UL, 256UL, 257UL, 1UL, 1000UL, 513UL, 2UL, 4096UL, 5UL}) {
    std::vector<std::uint64_t> words(n);
    rng.fill(words);
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(words[k], reference()) << "fill of " << n << ", word " << k;
    ASSERT_EQ(rng(), reference()) << "draw after a fill of " << n;
  }
}

TEST(Rng, ACopyReplaysTheSameWords) {
  Rng rng(some_states());
  for (int i = 0; i < 100; ++i) rng();
  Rng copy = rng;
  std::vector<std::uint64_t> a(700), b(700);
  rng.fill(a);
  copy.fill(b);
  EXPECT_EQ(a, b);
}

TEST(Rng, BlockGeneratorAgreesWithScalarChains) {
  Rng vector(some_states()), scalar(some_states());
  std::array<std::uint64_t, Rng::kBuffered> a{}, b{};
  for (int block = 0; block < 4; ++block) {
    vector.generate(a.data());
    scalar.generate_scalar(b.data());
    ASSERT_EQ(a, b) << "block " << block;
  }
}

// Common random numbers and independent runs both rest on this: a generator depends on all of (seed,
// run, stream) and on nothing else. Neighbouring arguments (where a careless derivation, e.g. seed + run,
// collides) give different generators, and within one the four streams differ: over 16 seeds x 16
// runs x 4 streams, the first 8 words (two of each stream) are all distinct, and a second make_rng with
// the same arguments replays them.
TEST(MakeRng, EverySeedRunAndStreamHasItsOwnGenerator) {
  std::set<std::uint64_t> words;
  std::size_t drawn = 0;
  for (std::uint64_t seed = 0; seed < 16; ++seed)
    for (std::uint64_t run = 0; run < 16; ++run)
      for (std::uint64_t stream = 0; stream < 4; ++stream) {
        Rng rng = make_rng(seed, run, stream), again = make_rng(seed, run, stream);
        for (int i = 0; i < 8; ++i, ++drawn) {
          const std::uint64_t word = rng();
          ASSERT_EQ(again(), word) << "seed " << seed << ", run " << run << ", stream " << stream;
          words.insert(word);
        }
      }
  EXPECT_EQ(words.size(), drawn);  // 8192 random 64-bit words collide with probability ~2e-12
}

}  // namespace
