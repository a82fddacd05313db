#pragma once
// Park-and-charge in the SUMO plant: the energy electric cars take while parked at the suburbs'
// charging stations, and with `plant.chargers` a finite number of charge points per location.
//
// SUMO 1.15's chargingStation charges every car parked along it (at its power x efficiency, up to the
// battery's maximumBatteryCapacity). With finite chargers ergopark hands the charge points out
// (charger_queue.hpp: first come, first served; a charger frees when its car is full or leaves) and
// keeps SUMO from charging a car that waits: its battery's maximumBatteryCapacity is set to its charge
// while it waits (SUMO charges nothing into a full battery, and a parked car draws nothing), and given
// back when it takes a charger. So the charging itself stays SUMO's (power, efficiency, the battery),
// and only cars on a charger charge.
//
// Accumulated into StepTotals: energy_charged_wh += the rise of each charging car's battery since it
// parked (read at parking and when it takes a charger; then on a finite charger every SUMO step, until
// it is full or leaves, elsewhere at each step's end), and the
// same per location chosen (charged_wh_by_choice, with electric_by_choice the electric cars that parked,
// for the learned charge_kwh); with finite chargers, per SUMO step of dt:
//   charger_s += dt x chargers in use,  ev_queue_s += dt x cars waiting;  chargers = charge points.
#include "sumo/charger_queue.hpp"
#include "sumo/step_totals.hpp"
#include "sumo/traffic.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace ergopark::sumo {

class ParkAndCharge {
 public:
  // locations: suburbs then the City; chargers: location -> charge points (a location not named: every
  // car parked there charges, as SUMO has it).
  ParkAndCharge(Traffic& traffic, const std::vector<std::string>& locations, const std::map<std::string, int>& chargers);

  void begin_day();  // a fresh simulation: no car parked, every charger free
  // A commuter's car began parking now in location `at` (none: outside every location); chosen: the
  // location its commuter chose.
  void parked(const std::string& vehicle, std::optional<std::size_t> at, std::size_t chosen, StepTotals& totals);
  // After each SUMO step: `left` are the vehicles that left the network in it.
  void observe(double dt, const std::vector<std::string>& left, StepTotals& totals);
  void finish_step(StepTotals& totals);  // reads the charging cars' batteries

 private:
  struct Car {
    std::size_t chosen = 0;
    std::optional<std::size_t> lot;  // its location's chargers, if they are finite
    double last_wh = 0.0;            // its charge when last read
    double full_wh = 0.0;            // its battery's capacity (finite chargers)
    bool charging = false;           // on a charger (always, where chargers are unlimited)
  };
  void take_charger(const std::string& vehicle, Car& car);
  void read(Car& car, double wh, StepTotals& totals);  // counts the rise since last read

  Traffic& traffic_;
  std::vector<std::optional<std::size_t>> lot_of_location_;  // index into lots_
  std::vector<ChargerQueue> lots_;
  double chargers_ = 0.0;                             // charge points in all lots
  std::unordered_map<std::string, Car> cars_;         // parked electric cars, today
  // Their IDs in the order they parked: a step's energy is summed in that order, not the hash map's, so
  // that the floating-point sum is the same from run to run and as before finite chargers.
  std::vector<std::string> parked_order_;
};

}  // namespace ergopark::sumo
