#include "scenario/sections.hpp"

#include "scenario/blocks.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ergopark::scenario::sections {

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

}  // namespace ergopark::scenario::sections
