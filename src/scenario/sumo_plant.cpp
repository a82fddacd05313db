#include "scenario/sections.hpp"

#include "sumo/option_policy.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace ergopark::scenario::sections {
namespace {

double positive_seconds(MapReader& map, std::string_view key, double fallback) {
  const auto value = map.number(key, false);
  if (value) map.check(key, *value > 0.0, "a duration > 0 (seconds)", *value);
  return value.value_or(fallback);
}

}  // namespace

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
  if (const auto days = pm.count("meso_days", false, {1, io::kDays.max, "days"})) {
    s.meso_days = *days;
    if (s.model != sumo::TrafficModel::micro || s.time_scale != sumo::TimeScale::day_to_day)
      pm.report("meso_days", "meso days settle a micro study day by day: expected model: micro and time_scale: day_to_day");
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
  if (s.persons && (s.model == sumo::TrafficModel::meso || s.meso_days > 0))
    pm.report("persons", fmt::format("persons need model: micro{} (SUMO 1.15's meso reports no parked cars to walk on from)",
                                     s.meso_days > 0 ? " on every day, no meso_days" : ""));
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
    if (s.model == sumo::TrafficModel::meso || s.meso_days > 0)
      pm.report("chargers", fmt::format("chargers need model: micro{} (SUMO 1.15's meso reports no parked cars to charge)",
                                        s.meso_days > 0 ? " on every day, no meso_days" : ""));
  }
  if (pm.has("fixed_incentive")) {
    pm.child("fixed_incentive", false);
    pm.report("fixed_incentive", "a fixed incentive is a policy now, for every plant: "
                                 "policies: [{name: fixed, type: fixed, incentive: {suburb: value} or auto}]");
  }
  if (d.size() != before) return std::nullopt;
  return s;
}

}  // namespace ergopark::scenario::sections
