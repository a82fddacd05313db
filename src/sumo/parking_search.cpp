#include "sumo/parking_search.hpp"

#include <algorithm>
#include <utility>

namespace ergopark::sumo {

ParkingSearch::ParkingSearch(const std::map<std::string, std::vector<std::string>>& alternatives,
                             const std::function<double(const std::string&, const std::string&)>& distance_m) {
  for (const auto& [area, listed] : alternatives) {
    std::vector<std::pair<double, std::string>> by_distance;
    for (const auto& other : listed)
      if (other != area) by_distance.emplace_back(distance_m(area, other), other);
    // stable: equal distances keep the rerouter's order
    std::stable_sort(by_distance.begin(), by_distance.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    auto& nearest = nearest_first_[area];
    for (auto& [distance, other] : by_distance) nearest.push_back(std::move(other));
  }
}

void ParkingSearch::reset(std::map<std::string, int> capacities) {
  capacities_ = std::move(capacities);
  held_.clear();
  parked_.clear();
  free_s_.clear();
  for (const auto& [area, spaces] : capacities_) {
    held_[area] = 0;
    parked_[area] = 0;
    free_s_[area] = 0.0;
  }
}

bool ParkingSearch::has_room(const std::string& area) const { return held_.at(area) < capacities_.at(area); }

bool ParkingSearch::claim(const std::string& area) {
  if (!has_room(area)) return false;
  ++held_.at(area);
  return true;
}

void ParkingSearch::release(const std::string& area) { --held_.at(area); }

std::optional<double> ParkingSearch::queue(const std::string& area, double now, double deadline_s) {
  double& free = free_s_.at(area);
  const double in_s = std::max(now, free);
  if (in_s > deadline_s) return std::nullopt;
  free = in_s + kEntranceHeadwayS;
  return in_s;
}

void ParkingSearch::enter(const std::string& area) { ++parked_.at(area); }

std::optional<std::string> ParkingSearch::next_area(const std::string& full_area) const {
  const auto it = nearest_first_.find(full_area);
  if (it == nearest_first_.end()) return std::nullopt;  // no rerouter on its edge: nowhere else to look
  for (const auto& area : it->second)
    if (capacities_.count(area) && has_room(area)) return area;
  return std::nullopt;
}

int ParkingSearch::parked(const std::string& area) const { return parked_.at(area); }

}  // namespace ergopark::sumo
