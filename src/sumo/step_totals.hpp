#pragma once
// What the SUMO plant accumulates over one step (a day, or a control period within one), and the
// congestion metrics it yields: each metric is declared once, its name (signal metric.<name>) beside
// how its value follows from the totals, so names and values cannot drift apart. See docs/sumo-plants.md,
// "Congestion metrics". Free of SUMO's headers: the CLI lays out the signals from the same table.
// Some metrics depend on the plant (MetricShape): per location chosen and per bus line with persons,
// the chargers' with finite chargers; a plant without them leaves them out rather than reporting 0.
#include "sumo/settings.hpp"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ergopark::sumo {

struct StepTotals {
  StepTotals(std::size_t classes, std::size_t locations, std::size_t bus_lines)
      : choices(classes * locations, 0.0), paid_for(locations, 0.0), trip_s_by_choice(locations, 0.0),
        trips_by_choice(locations, 0.0), unfinished_s_by_choice(locations, 0.0), unfinished_by_choice(locations, 0.0),
        charged_wh_by_choice(locations, 0.0), electric_by_choice(locations, 0.0),
        bus_s_by_line(bus_lines, 0.0), bus_person_s_by_line(bus_lines, 0.0), bus_load_max_by_line(bus_lines, 0.0) {}
  std::vector<double> choices;   // classes x locations, intended at departure
  std::vector<double> paid_for;  // commuters who parked in each location
  // Per location chosen, the trips ended and their seconds: door to door with persons, else by car from
  // home to wherever the car parked (what measured attributes learn, choice/learning.hpp).
  std::vector<double> trip_s_by_choice, trips_by_choice;
  // Per location chosen, the door-to-door trips that ended unfinished (door_to_door_s below) and their
  // seconds; mean_door_to_door_min.<location> counts them with the arrivals.
  std::vector<double> unfinished_s_by_choice, unfinished_by_choice;
  // Per location chosen, the energy the electric cars that parked took and their number (charge_kwh).
  std::vector<double> charged_wh_by_choice, electric_by_choice;
  double start_s = 0.0, duration_s = 0.0;  // the step's simulated span (at least one SUMO step)
  double vehicle_s = 0.0, time_loss_s = 0.0, trip_s = 0.0, search_s = 0.0;
  double cbd_vehicle_m = 0.0, cbd_vehicle_s = 0.0, cbd_halting_s = 0.0, co2_mg = 0.0, fuel_mg = 0.0;
  double cbd_parked = 0.0;       // the City's occupancy at the step's end
  double incentive_paid = 0.0;   // sum over suburbs of the incentive times the commuters who parked there
  double depart_delay_s = 0.0;   // waited for insertion, of the commuters counted in `insertions`
  std::size_t trips = 0, overflows = 0, failed = 0, teleports = 0, insertions = 0;
  // Persons (onward_trips.hpp): on foot from their car park to their destination.
  double walk_s = 0.0, wait_s = 0.0, ride_s = 0.0;  // person-seconds walking, waiting at bus stops, on buses
  // Door to door, of every commuter whose trip ended in the step, who chose the City / a suburb: arrived,
  // or (unfinished) failed to park or still on the way when the day ended, counted until then.
  double door_to_door_s[2] = {0.0, 0.0};
  std::size_t door_to_door_trips[2] = {0, 0};
  std::size_t persons_set_off = 0, denied_boardings = 0, persons_not_arrived = 0;
  double bus_s = 0.0, bus_person_s = 0.0, bus_load_max = 0.0;  // buses in service, persons aboard
  std::vector<double> bus_s_by_line, bus_person_s_by_line, bus_load_max_by_line;  // the same per line
  double energy_charged_wh = 0.0;                               // by parked electric cars
  // Finite chargers (charging.hpp): charge points, charger-seconds in use, car-seconds waiting for one.
  double chargers = 0.0, charger_s = 0.0, ev_queue_s = 0.0;
};

// The plant's metrics beyond the fixed ones: with persons, door to door per location chosen and the
// load per bus line; with finite chargers, their occupancy and queue.
struct MetricShape {
  std::vector<std::string> locations;  // suburbs then the City
  std::vector<std::string> bus_lines;  // the network's
  bool persons = false;
  bool chargers = false;
};
MetricShape metric_shape(const SumoSettings& settings, std::vector<std::string> locations);

// Every metric, name and value, in signal order; the names alone for the signal layout.
std::vector<std::pair<std::string, double>> step_metrics(const StepTotals& totals, const MetricShape& shape);
std::vector<std::string> metric_names(const MetricShape& shape);

}  // namespace ergopark::sumo
