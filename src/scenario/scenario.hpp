#pragma once
// A scenario file (YAML) and the typed, validated experiment it describes. See docs/scenarios.md for
// the format; scenarios/paper.yaml is the paper's Section IV.
#include "choice/population.hpp"
#include "loop/feedback_loop.hpp"
#include "loop/signals.hpp"
#include "policy/policy.hpp"
#include "scenario/blocks.hpp"
#include "sumo/settings.hpp"

#include <cstdint>
#include <memory>
#include <string_view>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::scenario {

struct Suburb {
  std::string name;
  std::optional<double> capacity;  // parking spaces, if the scenario states them
  ControllerKind controller_kind;
  FilterKind filter_kind;
  bool accept_unstable = false;    // run even if Theorem 1's stability precondition fails
  loop::SuburbControl control;     // its reference: the one in force at step 0
  // A within-day reference profile r(t): (time of day in s, vehicles) from that time on, sorted.
  std::vector<std::pair<double, double>> reference_profile;
};

// A policy a run may follow (`--policy NAME`): `controlled` (the suburbs' own controllers), `none`,
// and those the scenario's `policies:` list names.
struct NamedPolicy {
  std::string name;
  std::shared_ptr<const policy::Policy> policy;
};

// What changes while a run goes on (`events:`), the same under every policy: from `step` on, the
// driver classes and the references in force. Each change holds everything, not just what changed.
struct Events {
  std::vector<std::size_t> steps;                     // every step at which something changes, sorted
  std::vector<choice::ClassesFrom> classes;           // class changes
  std::vector<loop::ReferencesFrom> references;       // reference changes
  std::vector<sumo::CapacitiesFrom> capacities;       // SUMO: parking capacity changes
  bool empty() const { return steps.empty(); }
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
  // The money unit (`currency: CHF`): incentive weights are then utils per unit of it (an estimated cost
  // coefficient), so incentives, fees and payments are in it. Empty: in the model's own incentive units.
  std::string currency;
  std::string city;
  loop::CityMeasurement city_control;  // the City's reference (if set) and filter, for policies that regulate it
  std::optional<double> city_share;    // the reference as a share of the drivers (kept when their number changes)
  std::vector<Suburb> suburbs;
  std::vector<choice::DriverClass> classes;  // at step 0
  std::vector<NamedPolicy> policies;         // controlled, none, then the file's `policies:`
  Events events;
  EnsembleDefaults ensemble;
  std::optional<sumo::SumoSettings> sumo;  // set when plant.type is sumo

  std::size_t num_drivers() const;  // at step 0
  std::vector<double> references() const;  // at step 0
  // The drivers as one population (mixed-logit tastes drawn as run 0 of the seed draws them), and each
  // suburb's incentive limits: what the logit model (pi*, the linearisation) is computed from.
  // "CHF", or "incentive units" with no currency: how amounts of money are labelled.
  std::string money_unit() const { return currency.empty() ? "incentive units" : currency; }
  choice::Population population() const;
  // The same for other classes (the scenario's, changed: a model error), tastes drawn alike.
  choice::Population population(std::span<const choice::DriverClass> other) const;
  std::vector<std::optional<control::Limits>> incentive_limits() const;
  std::vector<std::string> suburb_names() const;
  std::vector<std::string> location_names() const;  // the suburbs, then the City: the population's order
  std::vector<std::string> class_names() const;
  // The loop under the named policy (default: the suburbs' own controllers), with the events'
  // reference changes. Throws InputError naming the policies there are for an unknown name.
  loop::FeedbackLoop feedback_loop(std::string_view policy = "controlled") const;
  std::vector<std::string> policy_names() const;
  loop::SignalLayout signal_layout(std::vector<std::string> metrics = {}) const;
  // The plant's metrics (signals metric.<name>): the SUMO plant's for these settings; none for the abstract one.
  std::vector<std::string> plant_metrics() const;
};

// Parses and validates; throws InputError listing every problem found (file, line, column, key).
// `keys_read`, if given, collects every key the loader asked for (the schema test's side of the check).
Scenario load_scenario(const std::filesystem::path& path, KeysRead* keys_read = nullptr);
// The same from text already in memory (`file` names it in messages).
Scenario parse_scenario(const std::string& text, const std::string& file, KeysRead* keys_read = nullptr);

}  // namespace ergopark::scenario
