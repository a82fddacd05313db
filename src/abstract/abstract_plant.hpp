#pragma once
// The paper's abstract drivers (Section IV): at every step each driver draws a location from the
// logit at the incentives pi[k]; the occupancy y[k] is the number of drivers per location.
// Random initial conditions, as in the paper: at step 0 each class draws from its own random choice
// probabilities (uniform on the simplex, Dirichlet(1, ..., 1)) instead of the logit.
#include "choice/population.hpp"
#include "loop/plant.hpp"

#include <optional>
#include <vector>

namespace ergopark::abstract {

class AbstractPlant final : public loop::Plant {
 public:
  // Throws std::invalid_argument for an inconsistent or empty population.
  explicit AbstractPlant(std::vector<choice::DriverClass> classes);

  void start_run(std::uint64_t run, random::Rng& rng) override;
  void step(std::size_t k, std::span<const double> incentive, random::Rng& rng,
            const loop::PlantOutput& out) override;

  const choice::Population& population() const { return population_; }

 private:
  std::vector<choice::DriverClass> classes_;
  bool heterogeneous_ = false;
  choice::Population population_;
  choice::Population::Workspace workspace_;
  std::vector<double> initial_probabilities_;  // classes x locations, drawn per run
};

}  // namespace ergopark::abstract
