#include "abstract/abstract_plant.hpp"

#include <algorithm>

namespace ergopark::abstract {
namespace {

bool any_heterogeneous(const std::vector<choice::DriverClass>& classes) {
  return std::any_of(classes.begin(), classes.end(), [](const auto& c) { return c.taste.heterogeneous(); });
}

// Homogeneous classes draw no tastes, so this generator is never advanced.
choice::Population homogeneous_population(const std::vector<choice::DriverClass>& classes) {
  random::Rng unused = random::make_rng(0, 0);
  return choice::Population(classes, unused);
}

}  // namespace

AbstractPlant::AbstractPlant(std::vector<choice::DriverClass> classes)
    : classes_(std::move(classes)),
      heterogeneous_(any_heterogeneous(classes_)),
      population_(homogeneous_population(classes_)),
      workspace_(population_.make_workspace()) {}

void AbstractPlant::start_run(std::uint64_t /*run*/, random::Rng& rng) {
  if (heterogeneous_) {
    population_ = choice::Population(classes_, rng);
    workspace_ = population_.make_workspace();
  }
  initial_probabilities_ = choice::random_choice_probabilities(population_.num_classes(), population_.num_locations(), rng);
}

void AbstractPlant::step(std::size_t k, std::span<const double> incentive, random::Rng& rng,
                         const loop::PlantOutput& out) {
  if (k == 0)
    population_.sample_given(initial_probabilities_, rng, workspace_, out.choices);
  else
    population_.sample(incentive, rng, workspace_, out.choices);
  const std::size_t locations = population_.num_locations();
  for (std::size_t c = 0; c < population_.num_classes(); ++c)
    for (std::size_t l = 0; l < locations; ++l) out.occupancy[l] += out.choices[c * locations + l];
}

}  // namespace ergopark::abstract
