#pragma once
// The scenario file's sections, each read in its own file: the City and the suburbs
// (city_and_suburbs.cpp), the driver classes (classes.cpp), the SUMO plant (sumo_plant.cpp), the
// policies (policies.cpp) and the events with every reference in force (events.cpp); scenario.cpp reads
// the file and calls them in order. Internal to the scenario reader: its users include scenario.hpp.
#include "choice/population.hpp"
#include "io/count.hpp"
#include "scenario/scenario.hpp"
#include "scenario/yaml_reader.hpp"
#include "sumo/settings.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::scenario::sections {

// A class's drivers are each drawn and simulated every step: beyond a million, check and a run take
// minutes, and the total over all classes is held to the same.
inline constexpr io::CountRange kClassDrivers{1, 1'000'000, "drivers"};

// [A-Za-z][A-Za-z0-9_-]*: what names a location, class, policy or scenario (they name files and columns).
bool valid_name(const std::string& name);
// `name` (required), reported unless valid_name.
std::optional<std::string> name_of(MapReader& map);

// `city: NAME`, or `city: {name, reference | share, filter}` when a policy is to regulate the City.
void parse_city(MapReader& top, Scenario& s);
// One entry of `suburbs:`; nullopt after reporting its problems.
std::optional<Suburb> parse_suburb(Diagnostics& d, const YAML::Node& node, const std::string& path);
// One entry of `classes:` (also a class as an event leaves it); nullopt after reporting its problems.
std::optional<choice::DriverClass> parse_class(Diagnostics& d, const YAML::Node& node, const std::string& path,
                                               const std::vector<std::string>& suburbs,
                                               const std::vector<std::string>& locations);
// plant: {type: sumo, network: DIR, ...}, its network read from `base`; nullopt after reporting.
std::optional<sumo::SumoSettings> parse_sumo(MapReader& pm, const std::filesystem::path& base,
                                             const std::vector<std::string>& suburbs, const std::string& city,
                                             const std::vector<std::string>& classes);
// `policies:`, after the built-in controlled and none.
void parse_policies(MapReader& top, Scenario& s);
// `events:` into s.events.
void parse_events(MapReader& top, const YAML::Node& root, Scenario& s, const std::vector<std::string>& locations);
// Within-day reference profiles merged into the events' reference changes.
void add_reference_profiles(MapReader& top, const YAML::Node& root, Scenario& s);
// Every reference in force against the spaces and drivers that can fill it.
void check_references(Diagnostics& d, const YAML::Node& root, const Scenario& s);

}  // namespace ergopark::scenario::sections
