#include "scenario/scenario.hpp"

#include "scenario/sections.hpp"
#include "sumo/step_totals.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <set>

namespace ergopark::scenario {
namespace {

// The `name` of every mapping in a list that has one (used before the items are parsed in full).
std::vector<std::string> names_in(const YAML::Node& list) {
  std::vector<std::string> names;
  if (!list.IsSequence()) return names;
  for (const auto& n : list) {
    if (!n.IsMap()) continue;
    const YAML::Node name = n["name"];
    if (name.IsDefined() && name.IsScalar()) names.push_back(name.Scalar());
  }
  return names;
}

template <class T, class Parse>
std::vector<T> parse_list(MapReader& top, std::string_view key, Parse parse) {
  std::vector<T> items;
  const YAML::Node list = top.child(key, true);
  if (!list.IsDefined()) return items;
  if (!list.IsSequence() || list.size() == 0) {
    top.report(key, "expected a non-empty list, found " + describe(list));
    return items;
  }
  for (std::size_t i = 0; i < list.size(); ++i)
    if (auto item = parse(list[i], top.key_path(key) + "[" + std::to_string(i) + "]")) items.push_back(std::move(*item));
  return items;
}

void check_unique_names(Diagnostics& d, const YAML::Node& root, const Scenario& s) {
  std::set<std::string> seen{s.city};
  const auto check = [&](const std::string& name, std::string_view list, std::size_t i) {
    if (!seen.insert(name).second)
      d.report(root[std::string(list)][i]["name"].Mark(), fmt::format("{}[{}].name", list, i),
               "expected a name not used by the city or another suburb, found '" + name + "' again");
  };
  for (std::size_t i = 0; i < s.suburbs.size(); ++i) check(s.suburbs[i].name, "suburbs", i);
  std::set<std::string> classes;
  for (std::size_t i = 0; i < s.classes.size(); ++i)
    if (!classes.insert(s.classes[i].name).second)
      d.report(root["classes"][i]["name"].Mark(), fmt::format("classes[{}].name", i),
               "expected a class name not used before, found '" + s.classes[i].name + "' again");
}

}  // namespace

std::vector<double> Scenario::references() const {
  std::vector<double> r;
  for (const auto& sub : suburbs) r.push_back(sub.control.reference);
  return r;
}

choice::Population Scenario::population() const { return population(classes); }

choice::Population Scenario::population(std::span<const choice::DriverClass> other) const {
  random::Rng taste = random::make_rng(ensemble.seed, 0);
  return choice::Population(other, taste);
}

std::vector<std::optional<control::Limits>> Scenario::incentive_limits() const {
  std::vector<std::optional<control::Limits>> limits;
  for (const auto& sub : suburbs) limits.push_back(sub.control.controller.limits());
  return limits;
}

std::vector<std::string> Scenario::policy_names() const {
  std::vector<std::string> names;
  for (const auto& p : policies) names.push_back(p.name);
  return names;
}

std::size_t Scenario::num_drivers() const {
  std::size_t n = 0;
  for (const auto& c : classes) n += c.count;
  return n;
}

std::vector<std::string> Scenario::suburb_names() const {
  std::vector<std::string> names;
  for (const auto& s : suburbs) names.push_back(s.name);
  return names;
}

std::vector<std::string> Scenario::location_names() const {
  std::vector<std::string> names = suburb_names();
  names.push_back(city);
  return names;
}

std::vector<std::string> Scenario::class_names() const {
  std::vector<std::string> names;
  for (const auto& c : classes) names.push_back(c.name);
  return names;
}

loop::FeedbackLoop Scenario::feedback_loop(std::string_view policy) const {
  std::vector<loop::SuburbControl> controls;
  for (const auto& s : suburbs) controls.push_back(s.control);
  const auto it = std::find_if(policies.begin(), policies.end(), [&](const auto& p) { return p.name == policy; });
  if (it == policies.end())
    throw InputError({Problem{"command line", 0, 0, "--policy",
                              fmt::format("expected one of the scenario's policies ({}), found '{}'",
                                          fmt::join(policy_names(), ", "), policy)}});
  return loop::FeedbackLoop(controls, it->policy, events.references, city_control);
}

loop::SignalLayout Scenario::signal_layout(std::vector<std::string> metrics) const {
  const bool priced = std::any_of(policies.begin(), policies.end(), [](const auto& p) { return p.policy->prices_city(); });
  return loop::SignalLayout(suburb_names(), city, class_names(), std::move(metrics), priced);
}

std::vector<std::string> Scenario::plant_metrics() const {
  if (!sumo) return {};
  return sumo::metric_names(sumo::metric_shape(*sumo, signal_layout().locations()));
}

Scenario parse_scenario(const std::string& text, const std::string& file, KeysRead* keys_read) {
  // Not const: a const Node's operator[] answers a missing key with an invalid node, which throws on
  // IsSequence() or Mark(); a mutable one answers with an undefined node.
  YAML::Node root = load_document(text, file);
  Diagnostics d(file, keys_read);
  Scenario s;
  s.source = text;
  MapReader top(d, root, "");
  if (!top.ok()) d.throw_if_any();
  s.name = sections::name_of(top).value_or("");
  s.description = top.text("description", false).value_or("");
  if (auto currency = top.text("currency", false)) {
    if (currency->empty() || currency->size() > 12 ||
        std::any_of(currency->begin(), currency->end(), [](unsigned char c) { return std::isspace(c) || std::iscntrl(c); }))
      top.report("currency", fmt::format("expected a money unit such as EUR or CHF (1-12 characters, no spaces), found '{}'",
                                         *currency));
    else
      s.currency = *currency;
  }
  sections::parse_city(top, s);

  s.suburbs = parse_list<Suburb>(top, "suburbs", [&](const YAML::Node& n, const std::string& path) {
    return sections::parse_suburb(d, n, path);
  });
  const std::vector<std::string> suburb_names = names_in(root["suburbs"]);
  std::vector<std::string> locations = suburb_names;
  locations.push_back(s.city);
  s.classes = parse_list<choice::DriverClass>(top, "classes", [&](const YAML::Node& n, const std::string& path) {
    return sections::parse_class(d, n, path, suburb_names, locations);
  });

  if (s.num_drivers() > sections::kClassDrivers.max)
    d.report(root["classes"].Mark(), "classes",
             fmt::format("expected at most {} drivers in all classes together, found {}", sections::kClassDrivers.max, s.num_drivers()));
  if (s.city_share) s.city_control.reference = *s.city_share * static_cast<double>(s.num_drivers());

  if (YAML::Node plant = top.child("plant", false); plant.IsDefined()) {
    MapReader pm(d, plant, "plant");
    const auto type = pm.text("type", true);
    if (type == "sumo") {
      s.sumo = sections::parse_sumo(pm, std::filesystem::path(file).parent_path(), suburb_names, s.city, names_in(root["classes"]));
    } else if (type && *type != "abstract") {
      pm.report("type", "expected abstract or sumo, found '" + *type + "'");
    }
    pm.finish();
  }
  // Why no class may learn from the plant, if none may.
  const std::string no_learning =
      !s.sumo ? "measured attributes need plant: sumo (the abstract plant measures no trips)"
      : s.sumo->time_scale == sumo::TimeScale::within_day
          ? "measured attributes need time_scale: day_to_day (they are learned from the previous day)"
          : "";
  if (!no_learning.empty())
    for (std::size_t i = 0; i < s.classes.size(); ++i)
      if (!s.classes[i].measured.empty())
        d.report(root["classes"][i]["measured"].Mark(), fmt::format("classes[{}].measured", i), no_learning);
  // Charging is read from the cars SUMO reports parking; meso reports none, so charge_kwh would never move.
  if (no_learning.empty() && (s.sumo->model == sumo::TrafficModel::meso || s.sumo->meso_days > 0))
    for (std::size_t i = 0; i < s.classes.size(); ++i)
      for (const auto& m : s.classes[i].measured)
        if (m.measure == choice::Measure::charge_kwh)
          d.report(root["classes"][i]["measured"]["charge_kwh"].Mark(), fmt::format("classes[{}].measured.charge_kwh", i),
                   "charge_kwh needs model: micro (SUMO 1.15's meso reports no parked cars, so none is seen to charge)");

  if (YAML::Node e = top.child("ensemble", false); e.IsDefined()) {
    MapReader em(d, e, "ensemble");
    s.ensemble.runs = em.count("runs", false, io::kRuns).value_or(s.ensemble.runs);
    s.ensemble.steps = em.count("steps", false, io::kSteps).value_or(s.ensemble.steps);
    s.ensemble.seed = em.count("seed", false, io::kSeed).value_or(s.ensemble.seed);
    em.finish();
  }
  if (d.empty()) {
    sections::parse_policies(top, s);
    sections::parse_events(top, root, s, locations);
    if (!no_learning.empty())
      for (const auto& change : s.events.classes)
        for (std::size_t c = 0; c < change.classes.size(); ++c)
          if (!change.classes[c].measured.empty() && s.classes[c].measured.empty())  // else refused above
            d.report(root["events"].Mark(), "events", no_learning + ", found in class " + change.classes[c].name);
    sections::add_reference_profiles(top, root, s);
  } else {
    top.child("policies", false), top.child("events", false);  // known keys; parsed once the rest is valid
  }
  top.finish();

  if (s.sumo)
    for (std::size_t i = 0; i < s.suburbs.size(); ++i) {
      double spaces = 0.0;
      for (const auto& area : s.sumo->network.parking_areas.at(s.suburbs[i].name)) spaces += s.sumo->network.capacities.at(area);
      Suburb& sub = s.suburbs[i];
      if (sub.capacity && *sub.capacity > spaces)
        d.report(root["suburbs"][i]["capacity"].Mark(), fmt::format("suburbs[{}].capacity", i),
                 fmt::format("expected at most the {} parking spaces the network gives {}, found {}", spaces, sub.name,
                             *sub.capacity));
      if (!sub.capacity) sub.capacity = spaces;
    }
  if (!s.classes.empty() && d.empty()) sections::check_references(d, root, s);
  if (d.empty()) check_unique_names(d, root, s);
  d.throw_if_any();
  return s;
}

Scenario load_scenario(const std::filesystem::path& path, KeysRead* keys_read) {
  Scenario s = parse_scenario(read_input_file(path.string(), "cannot read the scenario file (does it exist?)"),
                              path.string(), keys_read);
  s.path = path;
  return s;
}

}  // namespace ergopark::scenario
