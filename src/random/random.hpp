#pragma once
// Every random draw in ergopark comes from an Rng derived from (seed, run index), so any single run
// can be replayed alone and results do not depend on how runs are spread over threads or processes.
#include <pcg_random.hpp>

#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

namespace ergopark::random {

// Four pcg64_fast streams used round-robin (word i of the stream comes from stream i mod 4). pcg64_fast
// is a 128-bit multiplicative LCG: the state is multiplied by M, and the word is the XSL-RR output of
// the new state. One chain is bound by that multiply's latency, so words are made 256 at a time into a
// buffer that draws and fill() read in order: with AVX-512, eight chains at once (each stream split
// into its even and odd words, stepped by M^2), ~0.35 ns a word against ~1 ns for four scalar chains.
// Either way the words are exactly pcg64_fast's (tests/unit/random_test.cpp), and fill(out) gives what
// out.size() calls of operator() would.
class Rng {
 public:
  using result_type = std::uint64_t;
  using State = pcg_extras::pcg128_t;
  // Each stream seeded as pcg64_fast(states[i]) seeds itself.
  explicit Rng(const std::array<State, 4>& states) {
    for (std::size_t i = 0; i < 4; ++i) state_[i] = states[i] | 3U;
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  result_type operator()() {
    if (next_ == kBuffered) refill();
    return buffer_[next_++];
  }

  void fill(std::span<std::uint64_t> out) {
    std::size_t i = 0;
    while (i < out.size()) {
      if (next_ == kBuffered) {
        // Whole blocks straight into out, then the buffer for the rest.
        for (; out.size() - i >= kBuffered; i += kBuffered) generate(out.data() + i);
        if (i == out.size()) break;
        refill();
      }
      const std::size_t n = std::min(kBuffered - next_, out.size() - i);
      std::copy_n(buffer_.begin() + static_cast<std::ptrdiff_t>(next_), n,
                  out.begin() + static_cast<std::ptrdiff_t>(i));
      next_ += n;
      i += n;
    }
  }

  static constexpr std::size_t kBuffered = 256;  // a multiple of 8: every block starts at stream 0

  // The kBuffered words after those made so far, straight into out (fill() calls it when the buffer is
  // used up, which keeps the stream in order).
  void generate(std::uint64_t* out);
  // The same by four scalar chains, whatever the CPU: the reference the vector path is tested against.
  void generate_scalar(std::uint64_t* out);

 private:
  // pcg64_fast's multiplier (pcg-cpp's default 128-bit one).
  static constexpr State kMultiplier = (State{2549297995355413924ULL} << 64) | 4865540595714422341ULL;
  static std::uint64_t output(State s) {
    const auto hi = static_cast<std::uint64_t>(s >> 64);
    const auto x = hi ^ static_cast<std::uint64_t>(s);
    const auto r = static_cast<unsigned>(hi >> 58);
    return (x >> r) | (x << ((64U - r) & 63U));
  }
  void refill() {
    generate(buffer_.data());
    next_ = 0;
  }

  std::array<State, 4> state_{};
  std::array<std::uint64_t, kBuffered> buffer_{};
  std::size_t next_ = kBuffered;
};

inline void Rng::generate_scalar(std::uint64_t* out) {
  State a = state_[0], b = state_[1], c = state_[2], d = state_[3];
  for (std::size_t i = 0; i < kBuffered; i += 4) {
    a *= kMultiplier;
    b *= kMultiplier;
    c *= kMultiplier;
    d *= kMultiplier;
    out[i] = output(a);
    out[i + 1] = output(b);
    out[i + 2] = output(c);
    out[i + 3] = output(d);
  }
  state_ = {a, b, c, d};
}

#if defined(__AVX512F__) && defined(__AVX512DQ__)
namespace detail {
// The high 64 bits of a * b for every 64-bit lane, b given as its 32-bit halves (b_lo, b_hi per lane).
inline __m512i mul_high(__m512i a, __m512i b_lo, __m512i b_hi) {
  const __m512i a_hi = _mm512_srli_epi64(a, 32);
  const __m512i ll = _mm512_mul_epu32(a, b_lo), lh = _mm512_mul_epu32(a, b_hi);
  const __m512i hl = _mm512_mul_epu32(a_hi, b_lo), hh = _mm512_mul_epu32(a_hi, b_hi);
  const __m512i low32 = _mm512_set1_epi64(0xffffffffLL);
  const __m512i mid = _mm512_add_epi64(_mm512_add_epi64(_mm512_srli_epi64(ll, 32), _mm512_and_si512(lh, low32)),
                                       _mm512_and_si512(hl, low32));
  return _mm512_add_epi64(_mm512_add_epi64(hh, _mm512_srli_epi64(lh, 32)),
                          _mm512_add_epi64(_mm512_srli_epi64(hl, 32), _mm512_srli_epi64(mid, 32)));
}
}  // namespace detail

inline void Rng::generate(std::uint64_t* out) {
  // Lane j < 4 of the vectors holds the state of stream j's next word, lane 4 + j that of the word after;
  // both step by M^2, so each vector is the next 8 words of the stream.
  constexpr State kSquare = kMultiplier * kMultiplier;
  alignas(64) std::array<std::uint64_t, 8> lo{}, hi{};
  for (std::size_t j = 0; j < 4; ++j) {
    const State first = state_[j] * kMultiplier, second = first * kMultiplier;
    lo[j] = static_cast<std::uint64_t>(first);
    hi[j] = static_cast<std::uint64_t>(first >> 64);
    lo[4 + j] = static_cast<std::uint64_t>(second);
    hi[4 + j] = static_cast<std::uint64_t>(second >> 64);
  }
  __m512i low = _mm512_load_si512(lo.data()), high = _mm512_load_si512(hi.data());
  const auto m_lo = static_cast<long long>(static_cast<std::uint64_t>(kSquare));
  const auto m_hi = static_cast<long long>(static_cast<std::uint64_t>(kSquare >> 64));
  const __m512i v_lo = _mm512_set1_epi64(m_lo), v_hi = _mm512_set1_epi64(m_hi);
  const __m512i v_lo_lo = _mm512_set1_epi64(m_lo & 0xffffffffLL);
  const __m512i v_lo_hi = _mm512_set1_epi64(static_cast<long long>(static_cast<std::uint64_t>(m_lo) >> 32));
  for (std::size_t i = 0;; i += 8) {
    // XSL-RR: (hi ^ lo) rotated right by the top 6 bits of hi.
    _mm512_storeu_si512(out + i, _mm512_rorv_epi64(_mm512_xor_si512(high, low), _mm512_srli_epi64(high, 58)));
    if (i + 8 == kBuffered) break;  // the last vector's states are the streams' states
    // (hi, lo) * (m_hi, m_lo) mod 2^128.
    const __m512i carry = detail::mul_high(low, v_lo_lo, v_lo_hi);
    high = _mm512_add_epi64(carry, _mm512_add_epi64(_mm512_mullo_epi64(low, v_hi), _mm512_mullo_epi64(high, v_lo)));
    low = _mm512_mullo_epi64(low, v_lo);
  }
  _mm512_store_si512(lo.data(), low);
  _mm512_store_si512(hi.data(), high);
  for (std::size_t j = 0; j < 4; ++j) state_[j] = (static_cast<State>(hi[4 + j]) << 64) | lo[4 + j];
}
#else
inline void Rng::generate(std::uint64_t* out) { generate_scalar(out); }
#endif

// SplitMix64 finaliser: decorrelates nearby (seed, run) pairs before they seed the generator.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The generator of run `run` of an experiment seeded with `seed`; `stream` separates independent
// uses within one run (e.g. driver tastes vs. choices) so adding one never shifts the other. Each of
// seed, run and stream is mixed apart before they are combined (random.cpp), so neighbouring arguments
// give unrelated generators. Out of line: it runs once per run, and a change to it rebuilds one file.
Rng make_rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream = 0);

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
