#pragma once
// What follows a commuter's parking in the SUMO plant: the trip on foot and by bus from the car park to
// the commuter's destination in the City (park-and-ride), and the charge an electric car takes while it
// stands (park-and-charge). See README.md, "Persons".
//
// With persons on, each commuter has a destination: one of the network's CBD edges (its middle), drawn
// once per run. When its car parks, wherever the search ended, a SUMO person appears where the car
// stands and follows SUMO's intermodal route to the destination: walk, ride a bus line, walk (or walk
// only where that is quicker, as from a City car park). Buses carry at most their vType's personCapacity;
// those a full bus leaves at the stop wait for the next one.
//
// Accumulated into StepTotals each step, for every person on foot:
//   wait_s += dt x persons waiting at the bus stops;  ride_s += dt x persons on buses;
//   walk_s += dt x (persons travelling - waiting - riding);
//   per arrival: door_to_door_s[group] += arrival - departure from home (group: chose the City or a suburb),
//                and the same per location chosen into trip_s_by_choice, trips_by_choice;
//   per departure of a full bus from a stop: denied_boardings += persons left waiting there;
//   per bus in service: bus_s += dt, bus_person_s += dt x persons aboard, bus_load_max = max persons aboard.
// Charging (with or without persons): for every parked car with a battery device, energy_wh += the rise
// of its charge since its parking began (read at parking and at each step's end).
#include "random/random.hpp"
#include "sumo/settings.hpp"
#include "sumo/step_totals.hpp"
#include "sumo/traffic.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace ergopark::sumo {

class OnwardTrips {
 public:
  // persons: whether commuters go on by foot and bus (else only charging is measured).
  OnwardTrips(Traffic& traffic, bool persons, std::vector<std::string> bus_stops);

  // Draws each driver's destination among cbd_edges (persons only; draws nothing otherwise).
  void start_run(const std::vector<std::string>& cbd_edges, std::size_t drivers, random::Rng& rng);
  void begin_day();  // a fresh simulation: nobody on foot, no bus, no car parked
  // A commuter's car began parking now; chosen: the location it chose (City last, for door_to_door_s's group).
  void parked(std::size_t driver, const std::string& vehicle, double now, double depart_s, std::size_t chosen,
              StepTotals& totals);
  void observe(double now, double dt, StepTotals& totals);  // after each SUMO step
  // Reads the parked cars' charge; at the day's end counts the persons still travelling.
  void finish_step(bool day_over, StepTotals& totals);
  bool travelling() const { return !persons_.empty(); }  // persons who have not reached their destination

  // The day's persons as they set off, for the day's plain-SUMO demand (a replay routes them alike).
  struct SetOff {
    std::string person;
    double time_s = 0.0;
    Place from;
    std::string to_edge;
  };
  const std::vector<SetOff>& set_off() const { return set_off_; }

 private:
  struct Person {
    double depart_s = 0.0;
    std::size_t chosen = 0;
  };
  struct Bus {
    int capacity = 0;
    std::string at_stop;  // where it stood in the last step ("" between stops)
  };
  struct Charging {
    std::string vehicle;
    double last_wh = 0.0;
  };

  Traffic& traffic_;
  bool persons_on_;
  std::vector<std::string> bus_stops_;
  std::vector<std::string> destinations_;                // per driver (CBD edge)
  std::unordered_map<std::string, Person> persons_;      // SUMO person ID -> its trip, while travelling
  std::unordered_map<std::string, Bus> buses_;           // in service
  std::vector<Charging> charging_;                       // parked cars with a battery
  std::vector<SetOff> set_off_;                          // today
};

}  // namespace ergopark::sumo
