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
// Free of SUMO's headers: distances come from a function (SUMO's router behind Traffic).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::sumo {

class ParkingSearch {
 public:
  // alternatives: per area, the areas its rerouter lists (NetworkLayout::search_alternatives);
  // distance_m(from, to): the road distance from area `from` to area `to`, asked once per pair.
  ParkingSearch(const std::map<std::string, std::vector<std::string>>& alternatives,
                const std::function<double(const std::string& from, const std::string& to)>& distance_m);

  // A new day (or a new run): every area empty, with these capacities (parking area ID -> spaces).
  void reset(std::map<std::string, int> capacities);
  // Takes a space in `area` for a car that reached it: false (and nothing counted) when it is full.
  bool park(const std::string& area);
  // Where a car that found `full_area` full drives next; none when no alternative has a free space.
  std::optional<std::string> next_area(const std::string& full_area) const;
  int parked(const std::string& area) const;  // throws std::out_of_range for an area not reset

 private:
  bool has_room(const std::string& area) const;

  std::map<std::string, std::vector<std::string>> nearest_first_;  // area -> its alternatives by distance
  std::map<std::string, int> capacities_;
  std::map<std::string, int> parked_;
};

}  // namespace ergopark::sumo
