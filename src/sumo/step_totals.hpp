#pragma once
// What the SUMO plant accumulates over one step (a day, or a control period within one), and the
// congestion metrics it yields: each metric is declared once, its name (signal metric.<name>) beside
// how its value follows from the totals, so names and values cannot drift apart. See README.md,
// "Congestion metrics". Free of SUMO's headers: the CLI lays out the signals from the same table.
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::sumo {

struct StepTotals {
  StepTotals(std::size_t classes, std::size_t locations)
      : choices(classes * locations, 0.0), paid_for(locations, 0.0), trip_s_by_choice(locations, 0.0),
        trips_by_choice(locations, 0.0) {}
  std::vector<double> choices;   // classes x locations, intended at departure
  std::vector<double> paid_for;  // commuters who parked in each location
  // Per location chosen, the trips ended and their seconds: door to door with persons, else by car from
  // home to wherever the car parked (what measured attributes learn, choice/learning.hpp).
  std::vector<double> trip_s_by_choice, trips_by_choice;
  double start_s = 0.0, duration_s = 0.0;  // the step's simulated span (at least one SUMO step)
  double vehicle_s = 0.0, time_loss_s = 0.0, trip_s = 0.0, search_s = 0.0;
  double cbd_vehicle_m = 0.0, cbd_vehicle_s = 0.0, cbd_halting_s = 0.0, co2_mg = 0.0, fuel_mg = 0.0;
  double cbd_parked = 0.0;       // the City's occupancy at the step's end
  double incentive_paid = 0.0;   // sum over suburbs of the incentive times the commuters who parked there
  double depart_delay_s = 0.0;   // waited for insertion, of the commuters counted in `insertions`
  std::size_t trips = 0, overflows = 0, failed = 0, teleports = 0, insertions = 0;
  // Persons (onward_trips.hpp): on foot from their car park to their destination.
  double walk_s = 0.0, wait_s = 0.0, ride_s = 0.0;  // person-seconds walking, waiting at bus stops, on buses
  double door_to_door_s[2] = {0.0, 0.0};            // of the persons arrived, who chose the City / a suburb
  std::size_t arrivals[2] = {0, 0};
  std::size_t persons_set_off = 0, denied_boardings = 0, persons_not_arrived = 0;
  double bus_s = 0.0, bus_person_s = 0.0, bus_load_max = 0.0;  // buses in service, persons aboard
  double energy_charged_wh = 0.0;                               // by parked electric cars
};

struct StepMetric {
  std::string_view name;
  double (*value)(const StepTotals&);
};

// Every metric, in signal order.
std::span<const StepMetric> step_metrics();
std::vector<std::string> metric_names();  // their names, in the same order

}  // namespace ergopark::sumo
