#include "scenario/sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ergopark::scenario::sections {
namespace {

// Overrides `over` laid onto `base`, key by key (maps merge, anything else replaces).
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsDefined() || !base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& entry : over) out[entry.first.Scalar()] = merged(base[entry.first.Scalar()], entry.second);
  return out;
}

}  // namespace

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

}  // namespace ergopark::scenario::sections
