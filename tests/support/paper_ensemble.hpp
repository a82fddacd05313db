#pragma once
// The paper scenario's ensemble, as the ensemble tests run it: the scenario, its abstract plants, the
// options of a reduced ensemble, and stats.csv's text to compare results byte for byte.
#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"

#include <memory>
#include <string>

namespace ergopark::test_support {

inline const scenario::Scenario& paper() {
  static const scenario::Scenario s = scenario::load_scenario(source_path("scenarios/paper.yaml"));
  return s;
}

inline loop::PlantFactory abstract_plants() {
  return [] { return std::make_unique<abstract::AbstractPlant>(paper().classes); };
}

inline loop::EnsembleOptions ensemble_options(std::size_t runs, std::size_t steps, std::uint64_t seed, std::size_t threads) {
  loop::EnsembleOptions o;
  o.runs = runs;
  o.steps = steps;
  o.seed = seed;
  o.threads = threads;
  return o;
}

inline std::string csv(const loop::StepStatistics& stats) { return app::stats_csv(paper().signal_layout(), stats); }

}  // namespace ergopark::test_support
