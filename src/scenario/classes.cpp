#include "scenario/sections.hpp"

#include "choice/learning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace ergopark::scenario::sections {
namespace {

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

}  // namespace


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

}  // namespace ergopark::scenario::sections
