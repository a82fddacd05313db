#pragma once
// The plant of Fig. 2: the drivers, abstract or in SUMO. It takes the offer of step k (the incentives
// pi[k], M, then the change f[k] of the City's parking fee) and returns what was realised: occupancy per
// location, each class's choices, plant metrics.
#include "random/random.hpp"

#include <algorithm>
#include <cstdint>
#include <span>

namespace ergopark::loop {

struct PlantOutput {
  std::span<double> occupancy;  // M + 1, City last
  std::span<double> choices;    // classes x (M + 1), row-major
  std::span<double> metrics;    // the plant's metric names, in order
};

class Plant {
 public:
  virtual ~Plant() = default;
  // Begins run `run` (random initial conditions come from rng).
  virtual void start_run(std::uint64_t run, random::Rng& rng) = 0;
  // Realises step k under the offer (M + 1). The outputs arrive zeroed.
  virtual void step(std::size_t k, std::span<const double> offer, random::Rng& rng, const PlantOutput& out) = 0;
  // What the authorities observed of step k, into measured (M + 1, City last), after step(): by default
  // the realised occupancy of each location. A plant may measure otherwise (e.g. committed choices
  // within a day).
  virtual void measure(const PlantOutput& out, std::span<double> measured) const {
    std::copy_n(out.occupancy.begin(), measured.size(), measured.begin());
  }
};

}  // namespace ergopark::loop
