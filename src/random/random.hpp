#pragma once
// Every random draw in ergopark comes from an Rng derived from (seed, run index), so any single run
// can be replayed alone and results do not depend on how runs are spread over threads or processes.
#include <pcg_random.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <span>

namespace ergopark::random {

// Four pcg64_fast streams used round-robin. The per-driver draws of the hot loop are bound by the
// latency of one 128-bit multiply per draw; fill() steps the four independent chains together, which
// keeps the multiplier busy (about 3x the throughput of one pcg64 here). fill(out) gives exactly what
// out.size() calls of operator() would.
class Rng {
 public:
  using result_type = std::uint64_t;
  explicit Rng(const std::array<pcg_extras::pcg128_t, 4>& states)
      : lanes_{pcg64_fast(states[0]), pcg64_fast(states[1]), pcg64_fast(states[2]), pcg64_fast(states[3])} {}
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  result_type operator()() {
    const result_type value = lanes_[next_]();
    next_ = (next_ + 1) % 4;
    return value;
  }

  void fill(std::span<std::uint64_t> out) {
    std::size_t i = 0;
    for (; i < out.size() && next_ != 0; ++i) out[i] = (*this)();
    for (; i + 4 <= out.size(); i += 4) {
      out[i] = lanes_[0]();
      out[i + 1] = lanes_[1]();
      out[i + 2] = lanes_[2]();
      out[i + 3] = lanes_[3]();
    }
    for (; i < out.size(); ++i) out[i] = (*this)();
  }

 private:
  std::array<pcg64_fast, 4> lanes_;
  std::size_t next_ = 0;
};

// SplitMix64 finaliser: decorrelates nearby (seed, run) pairs before they seed the generator.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The generator of run `run` of an experiment seeded with `seed`; `stream` separates independent
// uses within one run (e.g. driver tastes vs. choices) so adding one never shifts the other.
inline Rng make_rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream = 0) {
  std::array<pcg_extras::pcg128_t, 4> states{};
  std::uint64_t z = mix64(seed) ^ mix64(run + 0x632be59bd9b4e019ULL) ^ mix64(~stream);
  for (auto& state : states) {
    const std::uint64_t hi = z = mix64(z);
    const std::uint64_t lo = z = mix64(z);
    state = (static_cast<pcg_extras::pcg128_t>(hi) << 64) | lo;
  }
  return Rng(states);
}

// Uniform on [0, 1) with 53 random bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Standard exponential, used for Dirichlet(1, ..., 1) draws.
inline double standard_exponential(Rng& rng) { return -std::log1p(-uniform01(rng)); }

// Standard normal by Box-Muller (one of the pair; tastes are drawn once per run, so speed is moot).
inline double standard_normal(Rng& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace ergopark::random
