#include "sumo/charging.hpp"

#include <algorithm>

namespace ergopark::sumo {
namespace {
// SUMO 1.15 reports a battery's charge to 0.01 Wh: a car within that of its capacity is full.
constexpr double kReadWh = 0.01;
}  // namespace

ParkAndCharge::ParkAndCharge(Traffic& traffic, const std::vector<std::string>& locations,
                             const std::map<std::string, int>& chargers)
    : traffic_(traffic), lot_of_location_(locations.size()) {
  for (std::size_t l = 0; l < locations.size(); ++l)
    if (const auto it = chargers.find(locations[l]); it != chargers.end()) {
      lot_of_location_[l] = lots_.size();
      lots_.emplace_back(it->second);
      chargers_ += it->second;
    }
}

void ParkAndCharge::begin_day() {
  cars_.clear();
  parked_order_.clear();
  for (ChargerQueue& lot : lots_) lot.clear();
}

void ParkAndCharge::parked(const std::string& vehicle, std::optional<std::size_t> at, std::size_t chosen,
                           StepTotals& totals) {
  if (!traffic_.has_battery(vehicle)) return;
  totals.electric_by_choice[chosen] += 1.0;
  parked_order_.push_back(vehicle);
  Car& car = cars_[vehicle] = Car{chosen, at ? lot_of_location_[*at] : std::nullopt, traffic_.battery_wh(vehicle)};
  if (!car.lot) {
    car.charging = true;
    return;
  }
  car.full_wh = traffic_.battery_capacity_wh(vehicle);
  if (lots_[*car.lot].arrive(vehicle)) {
    car.charging = true;
    return;
  }
  traffic_.set_battery_capacity_wh(vehicle, car.last_wh);  // waits: SUMO charges nothing into a full battery
}

void ParkAndCharge::take_charger(const std::string& vehicle, Car& car) {
  traffic_.set_battery_capacity_wh(vehicle, car.full_wh);
  car.last_wh = traffic_.battery_wh(vehicle);
  car.charging = true;
}

void ParkAndCharge::read(Car& car, double wh, StepTotals& totals) {
  const double rise = std::max(0.0, wh - car.last_wh);
  totals.energy_charged_wh += rise;
  totals.charged_wh_by_choice[car.chosen] += rise;
  car.last_wh = wh;
}

void ParkAndCharge::observe(double dt, const std::vector<std::string>& left, StepTotals& totals) {
  if (cars_.empty()) return;
  // A car that left its car park charges no more, and frees its charger or its place in the queue.
  for (const std::string& v : left) {
    const auto it = cars_.find(v);
    if (it == cars_.end()) continue;
    if (it->second.lot) {
      ChargerQueue& lot = lots_[*it->second.lot];
      if (!it->second.charging) lot.withdraw(v);
      else if (const auto next = lot.release(v)) take_charger(*next, cars_.at(*next));
    }
    cars_.erase(it);
  }
  if (lots_.empty()) return;
  // Cars on a finite charger are read every step (whether full is asked anyway), so their energy is
  // counted up to the step they leave. A full car frees its charger for the first in the queue; it
  // stays parked, charged no more.
  for (ChargerQueue& lot : lots_) {
    const std::vector<std::string> on = lot.charging();  // a copy: release() changes the list
    for (const std::string& v : on) {
      Car& car = cars_.at(v);
      const double wh = traffic_.battery_wh(v);
      read(car, wh, totals);
      if (wh < car.full_wh - kReadWh) continue;
      if (const auto next = lot.release(v)) take_charger(*next, cars_.at(*next));
      cars_.erase(v);
    }
    totals.charger_s += dt * lot.in_use();
    totals.ev_queue_s += dt * static_cast<double>(lot.waiting());
  }
}

void ParkAndCharge::finish_step(StepTotals& totals) {
  totals.chargers = chargers_;
  std::erase_if(parked_order_, [this](const std::string& v) { return !cars_.count(v); });  // full, or gone
  // Cars on a finite charger were read in observe, every step.
  for (const std::string& v : parked_order_)
    if (Car& car = cars_.at(v); car.charging && !car.lot) read(car, traffic_.battery_wh(v), totals);
}

}  // namespace ergopark::sumo
