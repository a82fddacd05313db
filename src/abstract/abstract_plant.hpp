#pragma once
// The paper's abstract drivers (Section IV): at every step each driver draws a location from the
// logit at the incentives pi[k]; the occupancy y[k] is the number of drivers per location.
// Random initial conditions, as in the paper: at step 0 each class draws from its own random choice
// probabilities (uniform on the simplex, Dirichlet(1, ..., 1)) instead of the logit. Given a table of
// step-0 probabilities instead, every run starts from that one (e.g. everyone in the City), which is
// how `diagnose` shows that the loop forgets where it started.
#include "choice/population.hpp"
#include "loop/plant.hpp"

#include <optional>
#include <vector>

namespace ergopark::abstract {

class AbstractPlant final : public loop::Plant {
 public:
  // Throws std::invalid_argument for an inconsistent or empty population, or an initial table that is not
  // classes x locations (row-major, City last) with every row a probability distribution. `changes`
  // (events, sorted by step) replace the classes from their step on; each driver keeps its tastes.
  explicit AbstractPlant(std::vector<choice::DriverClass> classes,
                         std::optional<std::vector<double>> initial_probabilities = std::nullopt,
                         std::vector<choice::ClassesFrom> changes = {});

  void start_run(std::uint64_t run, random::Rng& rng) override;
  void step(std::size_t k, std::span<const double> offer, random::Rng& rng,
            const loop::PlantOutput& out) override;

  const choice::Population& population() const { return population_; }

 private:
  std::vector<choice::DriverClass> classes_;
  std::vector<choice::ClassesFrom> changes_;
  bool heterogeneous_ = false;
  choice::Population population_;
  choice::Population::Workspace workspace_;
  bool random_initial_ = true;                 // draw initial_probabilities_ per run (the paper)
  std::vector<double> initial_probabilities_;  // classes x locations
  std::optional<random::Rng> taste_rng_;       // the run's taste draws, replayed when classes change
};

}  // namespace ergopark::abstract
