#pragma once
// Parking search where SUMO has none: SUMO 1.15's mesoscopic model neither keeps a parking area's
// capacity (a car stops at a full area and is not counted) nor runs parking rerouters. ergopark then
// counts the parked cars itself and searches by the rule of SUMO's rerouters (MSTriggeredRerouter's
// parking-zone reroute with the default weights, parking.distanceto.weight = 1 and all others 0): a car
// that reaches a full area goes on to the nearest, by road, of the areas that the rerouter on that area's
// edge lists and that has a free space (all are `visible`, as networks/*/rerouters.add.xml declare
// them); ties go to the rerouter's order. With none free it stays where it is, searching (as in micro,
// it neither parks nor frees the road until it gives up).
//
// Nor has meso the queue at an area's entrance: in micro a car slows and pulls in from the lane, which
// admits about one car per kEntranceHeadwayS, and the cars bound for a space behind it wait. The search
// keeps that queue in its books: a car claims a space, queues at the entrance and is parked (counted)
// when its turn comes.
//
// Free of SUMO's headers: distances come from a function (SUMO's router behind Traffic).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::sumo {

class ParkingSearch {
 public:
  // One car per this many seconds through a roadside area's entrance: what SUMO 1.15's micro model
  // admitted into city's saturated suburb areas (docs/sumo-plants.md, "Meso that parts less").
  static constexpr double kEntranceHeadwayS = 3600.0 / 430.0;

  // alternatives: per area, the areas its rerouter lists (NetworkLayout::search_alternatives);
  // distance_m(from, to): the road distance from area `from` to area `to`, asked once per pair.
  ParkingSearch(const std::map<std::string, std::vector<std::string>>& alternatives,
                const std::function<double(const std::string& from, const std::string& to)>& distance_m);

  // A new day (or a new run): every area empty, its entrance free, with these capacities (area ID -> spaces).
  void reset(std::map<std::string, int> capacities);
  // Holds a space in `area` for a car on its way in: false (and nothing held) when every space is held.
  bool claim(const std::string& area);
  // A car that held a space gave up before it got in.
  void release(const std::string& area);
  // A car that holds a space in `area` reaches its entrance at `now`: when it gets in, the queue ahead
  // served one per kEntranceHeadwayS. None when that is after `deadline_s` (it gives up in the queue,
  // which it then leaves without taking a turn).
  std::optional<double> queue(const std::string& area, double now, double deadline_s);
  void enter(const std::string& area);  // its turn came: parked, counted
  // Where a car that found `full_area` full drives next; none when no alternative has a free space.
  std::optional<std::string> next_area(const std::string& full_area) const;
  int parked(const std::string& area) const;  // throws std::out_of_range for an area not reset

 private:
  bool has_room(const std::string& area) const;

  std::map<std::string, std::vector<std::string>> nearest_first_;  // area -> its alternatives by distance
  std::map<std::string, int> capacities_;
  std::map<std::string, int> held_;      // spaces claimed (parked or queued or on the way in)
  std::map<std::string, int> parked_;    // cars in
  std::map<std::string, double> free_s_;  // when the entrance takes its next car
};

}  // namespace ergopark::sumo
