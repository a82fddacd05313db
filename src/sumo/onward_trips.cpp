#include "sumo/onward_trips.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ergopark::sumo {
OnwardTrips::OnwardTrips(Traffic& traffic, bool persons, std::vector<std::string> bus_stops,
                         std::vector<std::string> bus_lines)
    : traffic_(traffic), persons_on_(persons), bus_stops_(std::move(bus_stops)), bus_lines_(std::move(bus_lines)) {}

void OnwardTrips::start_run(const std::vector<std::string>& cbd_edges, std::size_t drivers, random::Rng& rng) {
  destinations_.clear();
  if (!persons_on_) return;  // draws nothing, so runs without persons keep their random streams
  for (std::size_t i = 0; i < drivers; ++i) destinations_.push_back(cbd_edges[rng() % cbd_edges.size()]);
}

void OnwardTrips::begin_day() {
  persons_.clear();
  buses_.clear();
  set_off_.clear();
}

void OnwardTrips::parked(std::size_t driver, const std::string& vehicle, double now, double depart_s, std::size_t chosen,
                         StepTotals& totals) {
  if (!persons_on_) return;
  SetOff trip{fmt::format("person{}", driver), now, traffic_.parked_place(vehicle), destinations_[driver]};
  // A person SUMO finds no way for (a real net's walkable streets need not all join up) never arrives: it
  // stays among the travelling, counted as not arrived (and door to door until the day ends).
  persons_[trip.person] = Person{depart_s, chosen};
  if (!traffic_.add_person_trip(trip.person, trip.from, trip.to_edge)) return;
  set_off_.push_back(std::move(trip));
  ++totals.persons_set_off;
}

void OnwardTrips::observe(double now, double dt, const std::vector<std::string>& left, StepTotals& totals) {
  if (!persons_on_) return;
  for (const std::string& p : traffic_.persons_arrived()) {
    const auto it = persons_.find(p);
    if (it == persons_.end()) continue;
    const std::size_t chosen = it->second.chosen;
    count_door_to_door(now, it->second.depart_s, chosen, totals);
    totals.trip_s_by_choice[chosen] += now - it->second.depart_s;
    totals.trips_by_choice[chosen] += 1.0;
    persons_.erase(it);
  }
  for (const std::string& v : left) buses_.erase(v);
  for (const std::string& v : traffic_.departed()) {
    const std::string line = traffic_.line(v);
    if (line.empty()) continue;
    const auto known = std::find(bus_lines_.begin(), bus_lines_.end(), line);
    // A line the layout does not list (a scenario's own route files) counts in the totals only.
    buses_[v] = Bus{traffic_.person_capacity(v), static_cast<std::size_t>(known - bus_lines_.begin()), ""};
  }
  int riding = 0;
  for (auto& [id, bus] : buses_) {
    const BusState state = traffic_.bus_state(id);
    riding += state.persons;
    totals.bus_s += dt;
    totals.bus_person_s += dt * state.persons;
    totals.bus_load_max = std::max(totals.bus_load_max, static_cast<double>(state.persons));
    if (bus.line < bus_lines_.size()) {
      totals.bus_s_by_line[bus.line] += dt;
      totals.bus_person_s_by_line[bus.line] += dt * state.persons;
      totals.bus_load_max_by_line[bus.line] = std::max(totals.bus_load_max_by_line[bus.line], static_cast<double>(state.persons));
    }
    // A full bus that just left a stop left behind whoever still waits there.
    if (!bus.at_stop.empty() && state.at_stop.empty() && state.persons >= bus.capacity)
      totals.denied_boardings += static_cast<std::size_t>(traffic_.waiting_at(bus.at_stop));
    bus.at_stop = state.at_stop;
  }
  int waiting = 0;
  for (const std::string& stop : bus_stops_) waiting += traffic_.waiting_at(stop);
  totals.wait_s += dt * waiting;
  totals.ride_s += dt * riding;
  totals.walk_s += dt * std::max(0, static_cast<int>(persons_.size()) - waiting - riding);
}

void OnwardTrips::count_door_to_door(double now, double depart_s, std::size_t chosen, StepTotals& totals) {
  const std::size_t group = chosen + 1 == totals.trips_by_choice.size() ? 0 : 1;
  totals.door_to_door_s[group] += now - depart_s;
  ++totals.door_to_door_trips[group];
}

void OnwardTrips::unfinished(double now, double depart_s, std::size_t chosen, StepTotals& totals) {
  if (!persons_on_) return;
  count_door_to_door(now, depart_s, chosen, totals);
  totals.unfinished_s_by_choice[chosen] += now - depart_s;
  totals.unfinished_by_choice[chosen] += 1.0;
}

void OnwardTrips::finish_day(double now, StepTotals& totals) {
  totals.persons_not_arrived = persons_.size();
  for (const auto& [person, p] : persons_) unfinished(now, p.depart_s, p.chosen, totals);
}

}  // namespace ergopark::sumo
