#pragma once
// A scenario file (YAML) and the typed, validated experiment it describes. See README.md, "Scenario
// files", for the format; scenarios/paper.yaml is the paper's Section IV.
#include "choice/population.hpp"
#include "loop/feedback_loop.hpp"
#include "loop/signals.hpp"
#include "sumo/settings.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::scenario {

struct Suburb {
  std::string name;
  std::optional<double> capacity;  // parking spaces, if the scenario states them
  std::string controller_type;     // lag, pi or state_space
  std::string filter_type;         // delay, moving_average or state_space
  bool accept_unstable = false;    // run even if Theorem 1's stability precondition fails
  loop::SuburbControl control;
};

struct EnsembleDefaults {
  std::size_t runs = 100;
  std::size_t steps = 100;
  std::uint64_t seed = 1;
};

struct Scenario {
  std::filesystem::path path;
  std::string source;  // the file's text, recorded with results
  std::string name;
  std::string description;
  std::string city;
  std::vector<Suburb> suburbs;
  std::vector<choice::DriverClass> classes;
  EnsembleDefaults ensemble;
  std::optional<sumo::SumoSettings> sumo;  // set when plant.type is sumo

  std::size_t num_drivers() const;
  std::vector<std::string> suburb_names() const;
  std::vector<std::string> class_names() const;
  loop::FeedbackLoop feedback_loop() const;
  loop::SignalLayout signal_layout(std::vector<std::string> metrics = {}) const;
};

// Parses and validates; throws InputError listing every problem found (file, line, column, key).
Scenario load_scenario(const std::filesystem::path& path);
// The same from text already in memory (`file` names it in messages).
Scenario parse_scenario(const std::string& text, const std::string& file);

}  // namespace ergopark::scenario
