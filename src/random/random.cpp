#include "random/random.hpp"

namespace ergopark::random {

Rng make_rng(std::uint64_t seed, std::uint64_t run, std::uint64_t stream) {
  std::array<Rng::State, 4> states{};
  std::uint64_t z = mix64(seed) ^ mix64(run + 0x632be59bd9b4e019ULL) ^ mix64(~stream);
  for (auto& state : states) {
    const std::uint64_t hi = z = mix64(z);
    const std::uint64_t lo = z = mix64(z);
    state = (static_cast<pcg_extras::pcg128_t>(hi) << 64) | lo;
  }
  return Rng(states);
}

}  // namespace ergopark::random
