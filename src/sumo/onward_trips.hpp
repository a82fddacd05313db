#pragma once
// What follows a commuter's parking in the SUMO plant: the trip on foot and by bus from the car park to
// the commuter's destination in the City (park-and-ride; park-and-charge is charging.hpp). See docs/sumo-plants.md,
// "Persons".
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
//   per trip unfinished (the car failed to park; the person still on the way at the day's end): the same
//                until then into door_to_door_s, and per location into unfinished_s_by_choice;
//   per departure of a full bus from a stop: denied_boardings += persons left waiting there;
//   per bus in service: bus_s += dt, bus_person_s += dt x persons aboard, bus_load_max = max persons aboard,
//                       and the same per line (bus_s_by_line, ...: bus_lines' order).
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
  // persons: whether commuters go on by foot and bus (else nothing is measured); bus_lines: the network's.
  OnwardTrips(Traffic& traffic, bool persons, std::vector<std::string> bus_stops, std::vector<std::string> bus_lines);

  // Draws each driver's destination among cbd_edges (persons only; draws nothing otherwise).
  void start_run(const std::vector<std::string>& cbd_edges, std::size_t drivers, random::Rng& rng);
  void begin_day();  // a fresh simulation: nobody on foot, no bus
  // A commuter's car began parking now; chosen: the location it chose (City last, for door_to_door_s's group).
  void parked(std::size_t driver, const std::string& vehicle, double now, double depart_s, std::size_t chosen,
              StepTotals& totals);
  // After each SUMO step: `left` are the vehicles that left the network in it.
  void observe(double now, double dt, const std::vector<std::string>& left, StepTotals& totals);
  // A commuter's trip that ends at `now` without reaching its destination (its car failed to park):
  // counted door to door until then, so the means do not leave out the worst trips.
  void unfinished(double now, double depart_s, std::size_t chosen, StepTotals& totals);
  void finish_day(double now, StepTotals& totals);  // counts the persons still travelling, and their trips until now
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
  void count_door_to_door(double now, double depart_s, std::size_t chosen, StepTotals& totals);

  struct Person {
    double depart_s = 0.0;
    std::size_t chosen = 0;
  };
  struct Bus {
    int capacity = 0;
    std::size_t line = 0;  // index into bus_lines_
    std::string at_stop;   // where it stood in the last step ("" between stops)
  };

  Traffic& traffic_;
  bool persons_on_;
  std::vector<std::string> bus_stops_;
  std::vector<std::string> bus_lines_;
  std::vector<std::string> destinations_;                // per driver (CBD edge)
  std::unordered_map<std::string, Person> persons_;      // SUMO person ID -> its trip, while travelling
  std::unordered_map<std::string, Bus> buses_;           // in service
  std::vector<SetOff> set_off_;                          // today
};

}  // namespace ergopark::sumo
