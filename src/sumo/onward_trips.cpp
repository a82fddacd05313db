#include "sumo/onward_trips.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace ergopark::sumo {
OnwardTrips::OnwardTrips(Traffic& traffic, bool persons, std::vector<std::string> bus_stops)
    : traffic_(traffic), persons_on_(persons), bus_stops_(std::move(bus_stops)) {}

void OnwardTrips::start_run(const std::vector<std::string>& cbd_edges, std::size_t drivers, random::Rng& rng) {
  destinations_.clear();
  if (!persons_on_) return;  // draws nothing, so runs without persons keep their random streams
  for (std::size_t i = 0; i < drivers; ++i) destinations_.push_back(cbd_edges[rng() % cbd_edges.size()]);
}

void OnwardTrips::begin_day() {
  persons_.clear();
  buses_.clear();
  charging_.clear();
  set_off_.clear();
}

void OnwardTrips::parked(std::size_t driver, const std::string& vehicle, double now, double depart_s, std::size_t chosen,
                         StepTotals& totals) {
  if (traffic_.has_battery(vehicle)) charging_.push_back({vehicle, traffic_.battery_wh(vehicle)});
  if (!persons_on_) return;
  const SetOff& trip = set_off_.emplace_back(SetOff{fmt::format("person{}", driver), now, traffic_.parked_place(vehicle),
                                                    destinations_[driver]});
  traffic_.add_person_trip(trip.person, trip.from, trip.to_edge);
  persons_[trip.person] = Person{depart_s, chosen};
  ++totals.persons_set_off;
}

void OnwardTrips::observe(double now, double dt, StepTotals& totals) {
  if (!persons_on_ && charging_.empty()) return;
  const std::vector<std::string> left = traffic_.arrived();
  if (!charging_.empty())  // a car that left its car park charges no more
    std::erase_if(charging_, [&left](const Charging& c) { return std::find(left.begin(), left.end(), c.vehicle) != left.end(); });
  if (!persons_on_) return;
  for (const std::string& p : traffic_.persons_arrived()) {
    const auto it = persons_.find(p);
    if (it == persons_.end()) continue;
    const std::size_t chosen = it->second.chosen;
    const std::size_t group = chosen + 1 == totals.trips_by_choice.size() ? 0 : 1;
    totals.door_to_door_s[group] += now - it->second.depart_s;
    ++totals.arrivals[group];
    totals.trip_s_by_choice[chosen] += now - it->second.depart_s;
    totals.trips_by_choice[chosen] += 1.0;
    persons_.erase(it);
  }
  for (const std::string& v : left) buses_.erase(v);
  for (const std::string& v : traffic_.departed())
    if (!traffic_.line(v).empty()) buses_[v] = Bus{traffic_.person_capacity(v), ""};
  int riding = 0;
  for (auto& [id, bus] : buses_) {
    const BusState state = traffic_.bus_state(id);
    riding += state.persons;
    totals.bus_s += dt;
    totals.bus_person_s += dt * state.persons;
    totals.bus_load_max = std::max(totals.bus_load_max, static_cast<double>(state.persons));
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

void OnwardTrips::finish_step(bool day_over, StepTotals& totals) {
  for (Charging& c : charging_) {
    const double wh = traffic_.battery_wh(c.vehicle);
    totals.energy_charged_wh += std::max(0.0, wh - c.last_wh);
    c.last_wh = wh;
  }
  if (day_over) totals.persons_not_arrived = persons_.size();
}

}  // namespace ergopark::sumo
