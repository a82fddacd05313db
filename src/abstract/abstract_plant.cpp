#include "abstract/abstract_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

void check_initial_probabilities(const std::vector<double>& p, const choice::Population& population) {
  const std::size_t locations = population.num_locations();
  if (p.size() != population.num_classes() * locations)
    throw std::invalid_argument("abstract plant: the initial probabilities must be classes x locations");
  for (std::size_t c = 0; c < population.num_classes(); ++c) {
    double sum = 0.0;
    for (std::size_t l = 0; l < locations; ++l) {
      const double v = p[c * locations + l];
      if (!(v >= 0.0)) throw std::invalid_argument("abstract plant: an initial probability is negative or NaN");
      sum += v;
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw std::invalid_argument("abstract plant: the initial probabilities of a class do not sum to one");
  }
}

}  // namespace

AbstractPlant::AbstractPlant(std::vector<choice::DriverClass> classes,
                             std::optional<std::vector<double>> initial_probabilities,
                             std::vector<choice::ClassesFrom> changes)
    : classes_(std::move(classes)),
      changes_(std::move(changes)),
      heterogeneous_(any_heterogeneous(classes_)),
      population_(homogeneous_population(classes_)),
      workspace_(population_.make_workspace()) {
  if (initial_probabilities) {
    check_initial_probabilities(*initial_probabilities, population_);
    random_initial_ = false;
    initial_probabilities_ = std::move(*initial_probabilities);
  }
}

void AbstractPlant::start_run(std::uint64_t /*run*/, random::Rng& rng) {
  taste_rng_ = rng;
  if (!changes_.empty() && !heterogeneous_) {
    population_ = homogeneous_population(classes_);  // a run starts with the initial classes
    workspace_ = population_.make_workspace();
  }
  if (heterogeneous_) {
    population_ = choice::Population(classes_, rng);
    workspace_ = population_.make_workspace();
  }
  if (random_initial_)
    initial_probabilities_ =
        choice::random_choice_probabilities(population_.num_classes(), population_.num_locations(), rng);
}

void AbstractPlant::step(std::size_t k, std::span<const double> offer, random::Rng& rng,
                         const loop::PlantOutput& out) {
  if (const choice::ClassesFrom* change = choice::change_at(changes_, k)) {
    random::Rng taste = *taste_rng_;  // the same draws as at the start: each driver keeps its tastes
    population_ = choice::Population(change->classes, taste);
    workspace_ = population_.make_workspace();
  }
  if (k == 0)
    population_.sample_given(initial_probabilities_, rng, workspace_, out.choices);
  else
    population_.sample(offer, rng, workspace_, out.choices);
  const std::size_t locations = population_.num_locations();
  for (std::size_t c = 0; c < population_.num_classes(); ++c)
    for (std::size_t l = 0; l < locations; ++l) out.occupancy[l] += out.choices[c * locations + l];
}

}  // namespace ergopark::abstract
