#include "scenario/scenario.hpp"

#include "design/operating_point.hpp"
#include "policy/fixed.hpp"
#include "policy/lti.hpp"
#include "scenario/blocks.hpp"
#include "scenario/policies.hpp"
#include "scenario/yaml_reader.hpp"
#include "sumo/option_policy.hpp"
#include "sumo/step_totals.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace ergopark::scenario {
namespace {

// A class's drivers are each drawn and simulated every step: beyond a million, check and a run take
// minutes, and the total over all classes is held to the same.
inline constexpr io::CountRange kClassDrivers{1, 1'000'000, "drivers"};

// [A-Za-z][A-Za-z0-9_-]*, by hand: building a std::regex took ~0.2 ms of every start.
bool valid_name(const std::string& name) {
  const auto letter = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); };
  return !name.empty() && letter(name.front()) && std::all_of(name.begin(), name.end(), [&](char c) {
    return letter(c) || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::optional<std::string> name_of(MapReader& map) {
  auto name = map.text("name", true);
  if (name && !valid_name(*name)) {
    map.report("name", "expected a name of letters, digits, '_' or '-' starting with a letter, found '" + *name + "'");
    return std::nullopt;
  }
  return name;
}

// `city: NAME`, or `city: {name, reference | share, filter}` when a policy is to regulate the City.
void parse_city(MapReader& top, Scenario& s) {
  const YAML::Node node = top.child("city", false);
  if (node.IsDefined() && node.IsMap()) {
    MapReader cm(top.diagnostics(), node, "city");
    s.city = cm.text("name", true).value_or("city");
    const auto reference = cm.number("reference", false);
    const auto share = cm.number("share", false);
    if (reference && share) cm.report("share", "give either reference (vehicles) or share (of the drivers), not both");
    if (reference) {
      cm.check("reference", *reference >= 0.0, "a reference >= 0 (drivers)", *reference);
      s.city_control.reference = *reference;
    }
    if (share) {
      cm.check("share", *share >= 0.0 && *share <= 1.0, "a share from 0 to 1 of the drivers", *share);
      s.city_share = *share;
    }
    if (YAML::Node f = cm.child("filter", false); f.IsDefined()) {
      MapReader fm(top.diagnostics(), f, cm.key_path("filter"));
      if (auto filter = read_filter(fm, control::FilterStart::reference);
          filter && check_stability(cm, "filter", filter->system, false)) {
        s.city_control.filter = filter->system;
        s.city_control.filter_start = filter->start;
      }
      fm.finish();
    }
    cm.finish();
  } else {
    s.city = top.text("city", false).value_or("city");
  }
  if (!valid_name(s.city)) top.report("city", "expected a name of letters, digits, '_' or '-', found '" + s.city + "'");
}

std::optional<Suburb> parse_suburb(Diagnostics& d, const YAML::Node& node, const std::string& path) {
  MapReader map(d, node, path);
  if (!map.ok()) return std::nullopt;
  const std::size_t before = d.size();
  const std::string name = name_of(map).value_or("");
  // A number, or within a day a profile [[time_s, vehicles], ...] (the first value holds from the start).
  std::optional<double> reference;
  std::vector<std::pair<double, double>> profile;
  if (map.has("reference") && map.node()["reference"].IsSequence()) {
    const YAML::Node r = map.child("reference", true);
    for (std::size_t i = 0; i < r.size(); ++i) {
      const auto time = r[i].IsSequence() && r[i].size() == 2 ? as_number(r[i][0]) : std::nullopt;
      const auto value = r[i].IsSequence() && r[i].size() == 2 ? as_number(r[i][1]) : std::nullopt;
      if (!time || !value || *value < 0.0 || (!profile.empty() && *time <= profile.back().first)) {
        d.report(r[i].Mark(), map.key_path("reference"),
                 fmt::format("expected a number, or a profile of [time_s, vehicles >= 0] pairs in increasing time; "
                             "entry {} is {}", i, describe(r[i])));
        continue;
      }
      profile.emplace_back(*time, *value);
    }
    if (r.size() == 0) map.report("reference", "expected a number or a non-empty list of [time_s, vehicles] pairs");
    if (!profile.empty()) reference = profile.front().second;
  } else {
    reference = map.number("reference", true);
    if (reference) map.check("reference", *reference >= 0.0, "a reference >= 0 (drivers)", *reference);
  }
  const auto capacity = map.number("capacity", false);
  if (capacity) map.check("capacity", *capacity > 0.0, "a capacity > 0 (parking spaces)", *capacity);
  if (reference && capacity && *capacity > 0.0)
    map.check("reference", *reference <= *capacity, fmt::format("a reference <= capacity {}", *capacity), *reference);
  const bool accept_unstable = map.boolean("accept_unstable", false).value_or(false);
  std::optional<ControllerBlock> controller;
  std::optional<FilterBlock> filter;
  if (YAML::Node c = map.child("controller", true); c.IsDefined()) {
    MapReader cm(d, c, map.key_path("controller"));
    controller = read_controller(cm);
    cm.finish();
    if (controller && !check_stability(map, "controller", controller->system, accept_unstable)) controller.reset();
  }
  if (YAML::Node f = map.child("filter", true); f.IsDefined()) {
    MapReader fm(d, f, map.key_path("filter"));
    filter = read_filter(fm, loop::FilterStart::zero);
    fm.finish();
    if (filter && !check_stability(map, "filter", filter->system, accept_unstable)) filter.reset();
  }
  std::optional<control::Limits> limits;
  if (YAML::Node l = map.child("incentive_limits", false); l.IsDefined()) {
    MapReader lm(d, l, map.key_path("incentive_limits"));
    limits = read_limits(lm);
    if (controller && controller->system.is_strictly_proper())
      map.report("incentive_limits", "limits need a controller with direct feedthrough (D != 0) for anti-windup");
    lm.finish();
  }
  map.finish();
  if (d.size() != before || !reference || !controller || !filter) return std::nullopt;
  return Suburb{name, capacity, controller->kind, filter->kind, accept_unstable,
                loop::SuburbControl{*reference, control::Controller(controller->system, limits, controller->feedforward),
                                    filter->system, filter->start},
                std::move(profile)};
}

// A per-location table {location: value}, every location present.
std::optional<std::vector<double>> location_values(MapReader& map, std::string_view key,
                                                   const std::vector<std::string>& locations, bool required) {
  const YAML::Node node = map.child(key, required);
  if (!node.IsDefined()) return std::nullopt;
  MapReader table(map.diagnostics(), node, map.key_path(key));
  if (!table.ok()) return std::nullopt;
  std::vector<double> values;
  bool complete = true;
  for (const auto& l : locations) {
    const auto v = table.number(l, true);
    complete = complete && v.has_value();
    values.push_back(v.value_or(0.0));
  }
  table.finish();
  if (!complete) return std::nullopt;
  return values;
}

// sum_k gamma_lk X_lk per location, from `attributes: {location: {attribute: X}}` and
// `weights: {attribute: gamma}` (the same at every location) or `weights: {location: {attribute: gamma}}`.
// The attributes named in `measured` also keep their weight and value (the initial one) per location.
std::optional<std::vector<double>> attribute_sums(MapReader& map, const std::vector<std::string>& locations,
                                                  std::map<std::string, choice::MeasuredAttribute>& measured) {
  const YAML::Node attributes = map.child("attributes", true);
  const YAML::Node weights = map.child("weights", true);
  if (!attributes.IsDefined() || !weights.IsDefined()) return std::nullopt;
  Diagnostics& d = map.diagnostics();
  MapReader am(d, attributes, map.key_path("attributes"));
  MapReader wm(d, weights, map.key_path("weights"));
  if (!am.ok() || !wm.ok()) return std::nullopt;
  const bool per_location = std::any_of(weights.begin(), weights.end(), [](const auto& e) { return e.second.IsMap(); });
  std::vector<double> sums;
  bool complete = true;
  std::map<std::string, std::unique_ptr<MapReader>> shared_weights;
  for (const auto& l : locations) {
    const YAML::Node x = am.child(l, true);
    if (!x.IsDefined()) {
      complete = false;
      sums.push_back(0.0);
      continue;
    }
    MapReader xm(d, x, am.key_path(l));
    YAML::Node location_weights = per_location ? wm.child(l, true) : weights;
    if (!xm.ok() || !location_weights.IsDefined()) {
      complete = false;
      sums.push_back(0.0);
      continue;
    }
    double sum = 0.0;
    for (const auto& entry : x) {
      const std::string attribute = entry.first.as<std::string>("");
      const auto value = xm.number(attribute, true);
      const YAML::Node w = location_weights[attribute];
      const std::string weight_key = (per_location ? wm.key_path(l) : wm.path()) + "." + attribute;
      d.note_read(weight_key, "number");  // read by hand: weights may be shared or per location
      const auto gamma = as_number(w);
      if (!gamma) {
        d.report(w.IsDefined() ? w.Mark() : location_weights.Mark(), weight_key,
                 "expected a weight for attribute '" + attribute + "', found " + describe(w));
        complete = false;
      }
      if (value && gamma) sum += *value * *gamma;
      if (const auto m = measured.find(attribute); m != measured.end() && value && gamma) {
        m->second.weight[sums.size()] = *gamma;
        m->second.initial[sums.size()] = *value;
      }
      complete = complete && value.has_value();
    }
    xm.finish();
    sums.push_back(sum);
  }
  if (per_location) wm.finish();
  am.finish();
  if (!complete) return std::nullopt;
  return sums;
}

// `measured: {attribute: smoothing}`: the class's attributes learned from the plant (choice/learning.hpp).
// Attribute names are what the plant measures; their values in `attributes` are the initial ones.
std::map<std::string, choice::MeasuredAttribute> parse_measured(MapReader& map, std::size_t locations) {
  std::map<std::string, choice::MeasuredAttribute> measured;
  const YAML::Node node = map.child("measured", false);
  if (!node.IsDefined()) return measured;
  MapReader mm(map.diagnostics(), node, map.key_path("measured"));
  if (!mm.ok()) return measured;
  static const std::map<std::string, choice::Measure> known{{"travel_time_min", choice::Measure::travel_time_min},
                                                             {"charge_kwh", choice::Measure::charge_kwh}};
  for (const auto& entry : node) {
    const std::string attribute = entry.first.as<std::string>("");
    const auto smoothing = mm.number(attribute, true);
    const auto measure = known.find(attribute);
    if (measure == known.end()) {
      mm.report(attribute, "expected a measured attribute: travel_time_min or charge_kwh");
      continue;
    }
    if (!smoothing) continue;
    mm.check(attribute, *smoothing > 0.0 && *smoothing <= 1.0, "a smoothing weight in (0, 1]", *smoothing);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    measured[attribute] = choice::MeasuredAttribute{measure->second, *smoothing, std::vector<double>(locations, nan),
                                                   std::vector<double>(locations, nan)};
  }
  mm.finish();
  return measured;
}

std::optional<choice::DriverClass> parse_class(Diagnostics& d, const YAML::Node& node, const std::string& path,
                                               const std::vector<std::string>& suburbs,
                                               const std::vector<std::string>& locations) {
  MapReader map(d, node, path);
  if (!map.ok()) return std::nullopt;
  const std::size_t before = d.size();
  choice::DriverClass c;
  c.name = name_of(map).value_or("");
  if (const auto count = map.count("count", true, kClassDrivers)) c.count = *count;
  c.city_bias = map.number("bias", false).value_or(0.0);

  const YAML::Node iw = map.child("incentive_weight", true);
  if (auto scalar = as_number(iw)) {
    c.incentive_weight.assign(suburbs.size(), *scalar);
  } else if (iw.IsDefined()) {
    if (auto per = location_values(map, "incentive_weight", suburbs, true)) c.incentive_weight = *per;
  }

  const bool sums = map.has("utility");
  const bool named = map.has("attributes") || map.has("weights");
  std::optional<std::vector<double>> utility;
  if (sums && named) {
    map.report("utility", "give either utility (precomputed sums) or attributes with weights, not both");
  } else if (named) {
    auto measured = parse_measured(map, locations.size());
    utility = attribute_sums(map, locations, measured);
    for (auto& [attribute, m] : measured) {
      const auto missing = std::find_if(m.initial.begin(), m.initial.end(), [](double x) { return std::isnan(x); });
      if (utility && missing != m.initial.end())
        map.report("attributes", "expected measured attribute '" + attribute + "' at every location, missing at " +
                                     locations[static_cast<std::size_t>(missing - m.initial.begin())]);
      c.measured.push_back(std::move(m));
    }
  } else {
    utility = location_values(map, "utility", locations, true);
  }
  if (!named && map.has("measured")) map.report("measured", "measured attributes need attributes with weights");
  // Mark the alternative keys as known for the unknown-key check.
  map.child("utility", false), map.child("attributes", false), map.child("weights", false), map.child("measured", false);
  if (utility) c.attribute_utility = *utility;

  if (YAML::Node t = map.child("taste", false); t.IsDefined()) {
    MapReader tm(d, t, map.key_path("taste"));
    c.taste.incentive_weight_sd = tm.number("incentive_weight_sd", false).value_or(0.0);
    c.taste.bias_sd = tm.number("bias_sd", false).value_or(0.0);
    tm.check("incentive_weight_sd", c.taste.incentive_weight_sd >= 0.0, "a standard deviation >= 0",
             c.taste.incentive_weight_sd);
    tm.check("bias_sd", c.taste.bias_sd >= 0.0, "a standard deviation >= 0", c.taste.bias_sd);
    tm.finish();
  }
  map.finish();
  if (d.size() != before) return std::nullopt;
  return c;
}

double positive_seconds(MapReader& map, std::string_view key, double fallback) {
  const auto value = map.number(key, false);
  if (value) map.check(key, *value > 0.0, "a duration > 0 (seconds)", *value);
  return value.value_or(fallback);
}

// plant: {type: sumo, network: DIR, ...}: see docs/scenarios.md, "SUMO scenarios".
std::optional<sumo::SumoSettings> parse_sumo(MapReader& pm, const std::filesystem::path& base,
                                             const std::vector<std::string>& suburbs, const std::string& city,
                                             const std::vector<std::string>& classes) {
  sumo::SumoSettings s;
  Diagnostics& d = pm.diagnostics();
  const std::size_t before = d.size();
  if (auto network = pm.text("network", true)) {
    try {
      s.network = sumo::load_network_layout((base / *network).lexically_normal(), city);
      std::vector<std::string> locations = suburbs;
      locations.push_back(city);
      for (const auto& l : locations)
        if (!s.network.parking_areas.count(l))
          pm.report("network", "expected the network's layout.json to name parking areas for location '" + l +
                                   "', found none");
    } catch (const std::exception& e) {
      pm.report("network", e.what());
    }
  }
  if (auto scale = pm.text("time_scale", false)) {
    if (*scale == "within_day") s.time_scale = sumo::TimeScale::within_day;
    else if (*scale != "day_to_day") pm.report("time_scale", "expected day_to_day or within_day, found '" + *scale + "'");
  }
  if (auto model = pm.text("model", false)) {
    if (*model == "meso") s.model = sumo::TrafficModel::meso;
    else if (*model != "micro") pm.report("model", "expected micro or meso, found '" + *model + "'");
  }
  if (auto profile = pm.text("profile", false)) {
    if (*profile == "uniform") s.profile = sumo::DepartureProfile::uniform;
    else if (*profile != "triangular") pm.report("profile", "expected uniform or triangular, found '" + *profile + "'");
  }
  s.step_length_s = positive_seconds(pm, "step_length_s", s.step_length_s);
  s.peak_start_s = pm.number("peak_start_s", false).value_or(s.peak_start_s);
  pm.check("peak_start_s", s.peak_start_s >= 0.0, "a time >= 0 (seconds)", s.peak_start_s);
  s.peak_duration_s = positive_seconds(pm, "peak_duration_s", s.peak_duration_s);
  s.day_end_s = pm.number("day_end_s", false).value_or(s.peak_start_s + s.peak_duration_s + 1800.0);
  pm.check("day_end_s", s.day_end_s >= s.peak_start_s + s.peak_duration_s,
           fmt::format("a day end >= the end of the peak ({} s)", s.peak_start_s + s.peak_duration_s), s.day_end_s);
  s.control_period_s = positive_seconds(pm, "control_period_s", s.control_period_s);
  // SUMO counts time in whole milliseconds, and a step longer than the day would skip every departure.
  pm.check("step_length_s", s.step_length_s >= 0.001 && s.step_length_s <= s.day_end_s - s.peak_start_s,
           fmt::format("a step of 0.001 s to the day's {} s (day_end_s - peak_start_s)", s.day_end_s - s.peak_start_s),
           s.step_length_s);
  if (auto feedback = pm.text("feedback", false)) {
    if (*feedback == "committed") s.feedback = sumo::Feedback::committed;
    else if (*feedback != "occupancy") pm.report("feedback", "expected occupancy or committed, found '" + *feedback + "'");
    if (s.feedback == sumo::Feedback::committed && s.time_scale != sumo::TimeScale::within_day)
      pm.report("feedback", "expected occupancy for a day_to_day plant (committed projects a morning's choices to "
                            "its end: within_day only)");
  }
  s.parking_duration_s = positive_seconds(pm, "parking_duration_s", s.parking_duration_s);
  if (pm.has("search_limit_s")) s.search_limit_s = positive_seconds(pm, "search_limit_s", 0.0);
  if (YAML::Node types = pm.child("vehicle_types", true); types.IsDefined()) {
    MapReader tm(d, types, pm.key_path("vehicle_types"));
    for (const auto& c : classes)
      if (auto type = tm.text(c, true)) s.vehicle_types[c] = *type;
    tm.finish();
  }
  if (YAML::Node options = pm.child("sumo_options", false); options.IsDefined()) {
    if (!options.IsSequence()) pm.report("sumo_options", "expected a list of SUMO command-line words, found " + describe(options));
    else {
      for (std::size_t i = 0; i < options.size(); ++i) {
        if (!options[i].IsScalar())
          d.report(options[i].Mark(), fmt::format("{}[{}]", pm.key_path("sumo_options"), i),
                   "expected a SUMO command-line word, found " + describe(options[i]));
        else s.sumo_options.push_back(options[i].as<std::string>());
      }
      for (std::string& problem : sumo::sumo_option_problems(s.sumo_options)) pm.report("sumo_options", std::move(problem));
    }
  }
  s.persons = pm.boolean("persons", false).value_or(s.persons);
  // Meso starts no persons: SUMO 1.15's meso reports no parking cars to start a person from.
  if (s.persons && s.model == sumo::TrafficModel::meso)
    pm.report("persons", "persons need model: micro (SUMO 1.15's meso reports no parked cars to walk on from)");
  // bus_lines: {LINE: {period_s, capacity}}: the service a planner pairs with its incentives.
  if (YAML::Node lines = pm.child("bus_lines", false); lines.IsDefined()) {
    MapReader lm(d, lines, pm.key_path("bus_lines"));
    // A list or scalar here is reported by the reader; its entries are no {LINE: ...} to go through.
    for (const auto& entry : lm.ok() ? lm.node() : YAML::Node(YAML::NodeType::Map)) {
      const std::string line = entry.first.Scalar();
      if (std::find(s.network.bus_lines.begin(), s.network.bus_lines.end(), line) == s.network.bus_lines.end()) {
        lm.child(line, false);
        lm.report(line, fmt::format("expected a bus line of the network (layout.json bus_lines: {}), found '{}'",
                                    fmt::join(s.network.bus_lines, ", "), line));
        continue;
      }
      MapReader sm(d, lm.child(line, true), lm.key_path(line));
      sumo::BusService& service = s.bus_lines[line];
      service.period_s = sm.number("period_s", false);
      // SUMO departs a flow's vehicles on its steps: a headway below a step, or beyond the simulated
      // day (no second bus), is a typo.
      if (service.period_s)
        sm.check("period_s", *service.period_s >= s.step_length_s && *service.period_s <= s.day_end_s,
                 fmt::format("a headway from the step length {} s to day_end_s {} s", s.step_length_s, s.day_end_s),
                 *service.period_s);
      if (const auto capacity = sm.count("capacity", false, {1, 10'000, "persons"}))
        service.capacity_persons = static_cast<int>(*capacity);
      sm.finish();
    }
    lm.finish();
  }
  // chargers: {LOCATION: N}: charge points at a location's charging stations (finite chargers).
  if (YAML::Node chargers = pm.child("chargers", false); chargers.IsDefined()) {
    MapReader cm(d, chargers, pm.key_path("chargers"));
    std::vector<std::string> charged;
    for (const auto& [location, stations] : s.network.charging_stations) charged.push_back(location);
    for (const auto& entry : cm.ok() ? cm.node() : YAML::Node(YAML::NodeType::Map)) {
      const std::string location = entry.first.Scalar();
      const auto count = cm.count(location, true, {1, 10'000, "chargers"});
      if (!s.network.charging_stations.count(location)) {
        cm.report(location, fmt::format("expected a location with charging stations (layout.json charging_stations: "
                                        "{}), found '{}'", charged.empty() ? "none" : fmt::format("{}", fmt::join(charged, ", ")),
                                        location));
        continue;
      }
      if (count) s.chargers[location] = static_cast<int>(*count);
    }
    cm.finish();
    // Meso measures no charging: it reports no parked cars.
    if (s.model == sumo::TrafficModel::meso)
      pm.report("chargers", "chargers need model: micro (SUMO 1.15's meso reports no parked cars to charge)");
  }
  if (pm.has("fixed_incentive")) {
    pm.child("fixed_incentive", false);
    pm.report("fixed_incentive", "a fixed incentive is a policy now, for every plant: "
                                 "policies: [{name: fixed, type: fixed, incentive: {suburb: value} or auto}]");
  }
  if (d.size() != before) return std::nullopt;
  return s;
}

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

// `policies:`: each entry {name, type, ...parameters}, built by its type's registered parser.
void parse_policies(MapReader& top, Scenario& s) {
  Diagnostics& d = top.diagnostics();
  std::vector<control::Controller> controllers;
  for (const auto& sub : s.suburbs) controllers.push_back(sub.control.controller);
  s.policies.push_back({"controlled", std::make_shared<policy::LtiPolicy>(std::move(controllers))});
  s.policies.push_back({"none", std::make_shared<policy::FixedPolicy>(std::vector<double>(s.suburbs.size(), 0.0),
                                                                      "no incentives")});
  const YAML::Node list = top.child("policies", false);
  if (!list.IsDefined()) return;
  if (!list.IsSequence()) {
    top.report("policies", "expected a list of {name, type, ...}, found " + describe(list));
    return;
  }
  std::optional<std::vector<double>> operating;
  std::optional<choice::Population> population;
  const auto drivers = [&]() -> const choice::Population& {
    if (!population) population = s.population();
    return *population;
  };
  const PolicyContext context{
      s.suburb_names(),
      [&] {
        if (!operating) operating = design::operating_point(drivers(), s.references(), s.incentive_limits()).incentive;
        return *operating;
      },
      s.city_control.reference,
      [&] {
        const std::vector<double> none(s.suburbs.size() + 1, 0.0);
        const Eigen::VectorXd row = choice::response(drivers(), none).jacobian.row(static_cast<Eigen::Index>(s.suburbs.size()));
        return std::vector<double>(row.begin(), row.end());
      },
      [&](std::span<const double> direction, control::Limits limits) {
        const design::CityOperatingPoint p =
            design::city_operating_point(drivers(), direction, *s.city_control.reference, limits);
        return CityPoint{p.scale, p.slope, p.reached};
      }};
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader entry(d, list[i], fmt::format("policies[{}]", i));
    if (!entry.ok()) continue;
    const std::string name = name_of(entry).value_or("");
    const bool taken = std::any_of(s.policies.begin(), s.policies.end(), [&](const auto& p) { return p.name == name; });
    if (!name.empty() && taken)
      entry.report("name", fmt::format("expected a policy name not used before ({} are built in), found '{}'",
                                       "controlled and none", name));
    const std::string type = entry.text("type", true).value_or("");
    const auto registered = policy_registry();
    const auto it = std::find_if(registered.begin(), registered.end(), [&](const auto& r) { return type == r.type; });
    std::shared_ptr<const policy::Policy> built;
    if (it != registered.end()) {
      built = it->parse(entry, context);
    } else if (entry.has("type")) {
      std::vector<std::string> types;
      for (const auto& r : registered) types.emplace_back(r.type);
      entry.report("type", fmt::format("expected one of {}, found '{}'", fmt::join(types, ", "), type));
    }
    entry.finish();
    if (built && !taken && !name.empty()) s.policies.push_back({name, std::move(built)});
  }
}

// Overrides `over` laid onto `base`, key by key (maps merge, anything else replaces).
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsDefined() || !base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& entry : over) out[entry.first.Scalar()] = merged(base[entry.first.Scalar()], entry.second);
  return out;
}

// `events:`: from `step` on, class keys ({class: {utility: ..., attributes: ..., count: ...}}) and
// references ({suburb: {reference: r}}) change; changes accumulate in step order.
void parse_events(MapReader& top, const YAML::Node& root, Scenario& s, const std::vector<std::string>& locations) {
  Diagnostics& d = top.diagnostics();
  const YAML::Node list = top.child("events", false);
  if (!list.IsDefined()) return;
  if (!list.IsSequence()) {
    top.report("events", "expected a list of {step, classes, suburbs}, found " + describe(list));
    return;
  }
  const std::vector<std::string> suburbs = s.suburb_names();
  const bool within_day = s.sumo && s.sumo->time_scale == sumo::TimeScale::within_day;
  std::vector<YAML::Node> class_nodes;
  for (const auto& c : root["classes"]) class_nodes.push_back(YAML::Clone(c));
  std::vector<double> reference = s.references();
  double city_reference = s.city_control.reference.value_or(loop::kNoReference);
  std::map<std::string, double> capacity_factor;  // location -> factor of the network's capacity, in force
  std::size_t previous = 0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader event(d, list[i], fmt::format("events[{}]", i));
    if (!event.ok()) continue;
    const std::size_t before = d.size();
    long long step = 0;
    if (within_day) {
      // Within a day an event is timed; it applies from the first control period that starts at or after it.
      const double time = event.number("time_s", true).value_or(0.0);
      step = static_cast<long long>(sumo::period_starting_at(*s.sumo, time));
      event.check("time_s", step > static_cast<long long>(previous) && time < s.sumo->day_end_s,
                  fmt::format("a time after the period that starts at {} s and before day_end_s {} (events come in "
                              "time order, after the first control period)",
                              s.sumo->peak_start_s + static_cast<double>(previous) * s.sumo->control_period_s,
                              s.sumo->day_end_s),
                  time);
    } else {
      step = static_cast<long long>(event.count("step", true, io::kSteps).value_or(0));
      event.check("step", step > static_cast<long long>(previous),
                  fmt::format("a step after {} (events come in step order, from step 1)", previous),
                  static_cast<double>(step));
    }
    previous = static_cast<std::size_t>(std::max(step, 0LL));
    bool references_changed = false;
    if (YAML::Node classes = event.child("classes", false); classes.IsDefined()) {
      MapReader cm(d, classes, event.key_path("classes"));
      for (std::size_t c = 0; c < s.classes.size(); ++c)
        if (YAML::Node over = cm.child(s.classes[c].name, false); over.IsDefined()) {
          if (s.sumo && over.IsMap() && over["count"])
            cm.report(s.classes[c].name, "a count event needs an abstract plant (SUMO homes are drawn per run)");
          class_nodes[c] = merged(class_nodes[c], over);
        }
      cm.finish();
      // The merged classes carry no positions of their own: their problems are the event's.
      Diagnostics merged_problems(d.file(), d.keys_read());
      std::vector<choice::DriverClass> changed;
      for (std::size_t c = 0; c < class_nodes.size(); ++c)
        if (auto parsed = parse_class(merged_problems, class_nodes[c], cm.key_path(s.classes[c].name), suburbs, locations))
          changed.push_back(std::move(*parsed));
      for (const Problem& p : merged_problems.problems()) d.report(classes.Mark(), p.key, p.message);
      if (d.size() == before) {
        if (s.city_share) {  // the City's share of a changed number of drivers
          std::size_t n = 0;
          for (const auto& c : changed) n += c.count;
          city_reference = *s.city_share * static_cast<double>(n);
          references_changed = true;
        }
        s.events.classes.push_back({previous, std::move(changed)});
      }
    }
    if (YAML::Node city = event.child("city", false); city.IsDefined()) {
      MapReader cm(d, city, event.key_path("city"));
      if (!s.city_control.reference)
        event.report("city", "expected no City event: the scenario sets no reference for the City (city: {name, reference})");
      else if (auto r = cm.number("reference", true)) {
        cm.check("reference", *r >= 0.0, "a reference >= 0 (drivers)", *r);
        city_reference = *r;
        references_changed = true;
      }
      cm.finish();
    }
    if (YAML::Node subs = event.child("suburbs", false); subs.IsDefined()) {
      MapReader sm(d, subs, event.key_path("suburbs"));
      for (std::size_t j = 0; j < suburbs.size(); ++j)
        if (YAML::Node over = sm.child(suburbs[j], false); over.IsDefined()) {
          MapReader om(d, over, sm.key_path(suburbs[j]));
          if (auto r = om.number("reference", true)) {
            om.check("reference", *r >= 0.0, "a reference >= 0 (drivers)", *r);
            reference[j] = *r;
          }
          om.finish();
        }
      sm.finish();
      references_changed = true;
    }
    if (references_changed && d.size() == before) s.events.references.push_back({previous, reference, city_reference});
    if (YAML::Node caps = event.child("capacity", false); caps.IsDefined()) {
      if (!s.sumo) event.report("capacity", "expected a SUMO plant (an abstract plant has no parking areas)");
      if (within_day)
        event.report("capacity", "expected a day_to_day plant: SUMO cannot change a parking area's capacity while it runs");
      MapReader cm(d, caps, event.key_path("capacity"));
      for (const auto& l : locations)
        if (auto f = cm.number(l, false)) {
          // At most 1000: layout.json's largest area (1e6 spaces) times that still fits SUMO's int.
          cm.check(l, *f >= 0.0 && *f <= 1000.0, "a factor from 0 to 1000 of the location's parking capacity (0 closes it)", *f);
          capacity_factor[l] = *f;
        }
      cm.finish();
      if (d.size() == before && s.sumo) {
        sumo::CapacitiesFrom change{previous, s.sumo->network.capacities};
        for (const auto& [location, factor] : capacity_factor)
          for (const auto& area : s.sumo->network.parking_areas.at(location))
            change.capacities[area] = static_cast<int>(std::floor(factor * s.sumo->network.capacities.at(area)));
        s.events.capacities.push_back(std::move(change));
      }
    }
    event.finish();
    if (d.size() == before) s.events.steps.push_back(previous);
  }
}

// Within-day reference profiles become reference changes at the control periods they start in, merged
// with the events' (a suburb with a profile takes no reference events).
void add_reference_profiles(MapReader& top, const YAML::Node& root, Scenario& s) {
  const bool any = std::any_of(s.suburbs.begin(), s.suburbs.end(), [](const Suburb& sub) { return !sub.reference_profile.empty(); });
  if (!any) return;
  if (!s.sumo || s.sumo->time_scale != sumo::TimeScale::within_day) {
    for (std::size_t i = 0; i < s.suburbs.size(); ++i)
      if (!s.suburbs[i].reference_profile.empty())
        top.diagnostics().report(root["suburbs"][i]["reference"].Mark(), fmt::format("suburbs[{}].reference", i),
                                 "expected a number: a reference profile [[time_s, vehicles], ...] needs a within_day SUMO plant");
    return;
  }
  std::map<std::size_t, std::map<std::size_t, double>> changes;  // step -> suburb -> reference
  for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
    const auto& profile = s.suburbs[j].reference_profile;
    for (std::size_t i = 1; i < profile.size(); ++i) {
      const auto step = static_cast<std::size_t>(
          std::max(1.0, sumo::period_starting_at(*s.sumo, profile[i].first)));
      changes[step][j] = profile[i].second;
    }
    for (const auto& r : s.events.references)
      if (!profile.empty() && r.reference[j] != s.suburbs[j].control.reference) {
        top.diagnostics().report(root["suburbs"][j]["reference"].Mark(), fmt::format("suburbs[{}].reference", j),
                                 "expected either a reference profile or reference events for " + s.suburbs[j].name + ", not both");
        return;
      }
  }
  std::vector<loop::ReferencesFrom> merged;
  loop::ReferencesFrom current{0, s.references(), s.city_control.reference.value_or(loop::kNoReference)};
  auto event = s.events.references.begin();
  std::set<std::size_t> steps;
  for (const auto& [step, values] : changes) steps.insert(step);
  for (const auto& r : s.events.references) steps.insert(r.step);
  for (const std::size_t step : steps) {
    if (event != s.events.references.end() && event->step == step) {
      for (std::size_t j = 0; j < s.suburbs.size(); ++j)
        if (s.suburbs[j].reference_profile.empty()) current.reference[j] = event->reference[j];
      current.city = event->city;
      ++event;
    }
    if (const auto it = changes.find(step); it != changes.end())
      for (const auto& [j, value] : it->second) current.reference[j] = value;
    current.step = step;
    merged.push_back(current);
    if (std::find(s.events.steps.begin(), s.events.steps.end(), step) == s.events.steps.end()) s.events.steps.push_back(step);
  }
  std::sort(s.events.steps.begin(), s.events.steps.end());
  s.events.references = std::move(merged);
}

// Every reference in force, at step 0 and from each event on, against what can fill it: the suburb's
// parking spaces and the drivers then in force (one reference, and all together). Wanted occupancies
// the drivers cannot fill wind the incentives up without end.
void check_references(Diagnostics& d, const YAML::Node& root, const Scenario& s) {
  std::vector<double> reference = s.references();
  double city = s.city_control.reference.value_or(loop::kNoReference);
  double drivers = static_cast<double>(s.num_drivers());
  std::vector<std::size_t> steps{0};
  for (const auto& change : s.events.classes) steps.push_back(change.step);
  for (const auto& change : s.events.references) steps.push_back(change.step);
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  for (const std::size_t step : steps) {
    if (const choice::ClassesFrom* change = choice::change_at(s.events.classes, step); change && change->step == step) {
      drivers = 0.0;
      for (const auto& c : change->classes) drivers += static_cast<double>(c.count);
    }
    for (const auto& change : s.events.references)
      if (change.step == step) reference = change.reference, city = change.city;
    // At step 0 the suburb's own key; later the events (or the suburb's profile) that set it.
    const std::string from = step == 0 ? "" : fmt::format(" from step {} on", step);
    const auto report = [&](std::size_t j, const std::string& message) {
      const bool own = step == 0 || !s.suburbs[j].reference_profile.empty();
      d.report(own ? root["suburbs"][j]["reference"].Mark() : root["events"].Mark(),
               own ? fmt::format("suburbs[{}].reference", j) : "events", message);
    };
    const std::size_t before = d.size();
    double wanted = 0.0;
    for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
      const Suburb& sub = s.suburbs[j];
      wanted += reference[j];
      if (sub.capacity && reference[j] > *sub.capacity)
        report(j, fmt::format("expected a reference <= the suburb's {} parking spaces{}, found {} for {}", *sub.capacity,
                              from, reference[j], sub.name));
      else if (reference[j] > drivers)
        report(j, fmt::format("expected a reference <= the number of drivers {}{}, found {} for {}", drivers, from,
                              reference[j], sub.name));
    }
    if (s.city_control.reference && city > drivers)
      d.report(step == 0 ? root["city"].Mark() : root["events"].Mark(), step == 0 ? "city.reference" : "events",
               fmt::format("expected a City reference <= the number of drivers {}{}, found {}", drivers, from, city));
    if (wanted > drivers && d.size() == before)  // else the sum only repeats what was said
      d.report(step == 0 ? root["suburbs"].Mark() : root["events"].Mark(), step == 0 ? "suburbs" : "events",
               fmt::format("expected references summing to at most the number of drivers {}{}, found {}", drivers,
                           from, wanted));
  }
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
  const YAML::Node root = load_document(text, file);
  Diagnostics d(file, keys_read);
  Scenario s;
  s.source = text;
  MapReader top(d, root, "");
  if (!top.ok()) d.throw_if_any();
  s.name = name_of(top).value_or("");
  s.description = top.text("description", false).value_or("");
  if (auto currency = top.text("currency", false)) {
    if (currency->empty() || currency->size() > 12 ||
        std::any_of(currency->begin(), currency->end(), [](unsigned char c) { return std::isspace(c) || std::iscntrl(c); }))
      top.report("currency", fmt::format("expected a money unit such as EUR or CHF (1-12 characters, no spaces), found '{}'",
                                         *currency));
    else
      s.currency = *currency;
  }
  parse_city(top, s);

  s.suburbs = parse_list<Suburb>(top, "suburbs", [&](const YAML::Node& n, const std::string& path) {
    return parse_suburb(d, n, path);
  });
  const std::vector<std::string> suburb_names = names_in(root["suburbs"]);
  std::vector<std::string> locations = suburb_names;
  locations.push_back(s.city);
  s.classes = parse_list<choice::DriverClass>(top, "classes", [&](const YAML::Node& n, const std::string& path) {
    return parse_class(d, n, path, suburb_names, locations);
  });

  if (s.num_drivers() > kClassDrivers.max)
    d.report(root["classes"].Mark(), "classes",
             fmt::format("expected at most {} drivers in all classes together, found {}", kClassDrivers.max, s.num_drivers()));
  if (s.city_share) s.city_control.reference = *s.city_share * static_cast<double>(s.num_drivers());

  if (YAML::Node plant = top.child("plant", false); plant.IsDefined()) {
    MapReader pm(d, plant, "plant");
    const auto type = pm.text("type", true);
    if (type == "sumo") {
      s.sumo = parse_sumo(pm, std::filesystem::path(file).parent_path(), suburb_names, s.city, names_in(root["classes"]));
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
  if (no_learning.empty() && s.sumo->model == sumo::TrafficModel::meso)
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
    parse_policies(top, s);
    parse_events(top, root, s, locations);
    if (!no_learning.empty())
      for (const auto& change : s.events.classes)
        for (std::size_t c = 0; c < change.classes.size(); ++c)
          if (!change.classes[c].measured.empty() && s.classes[c].measured.empty())  // else refused above
            d.report(root["events"].Mark(), "events", no_learning + ", found in class " + change.classes[c].name);
    add_reference_profiles(top, root, s);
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
  if (!s.classes.empty() && d.empty()) check_references(d, root, s);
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
