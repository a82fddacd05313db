#pragma once
// One car park's charge points (park-and-charge with finite chargers, docs/sumo-plants.md "Persons"). An electric
// car that parks takes a free charger if there is one, else it waits; a charger frees when its car is
// full or leaves, and the car that has waited longest takes it (first come, first served). Free of
// SUMO's headers: charging.hpp drives it from what SUMO reports.
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::sumo {

class ChargerQueue {
 public:
  explicit ChargerQueue(int chargers);  // chargers >= 1

  void clear();  // a fresh day: every charger free, nobody waiting
  // A car parked: true if it took a free charger, false if it waits.
  bool arrive(const std::string& car);
  // A car on a charger is done (full, or it left): its charger goes to the first waiting car, returned.
  std::optional<std::string> release(const std::string& car);
  // A waiting car left without charging.
  void withdraw(const std::string& car);

  int in_use() const { return static_cast<int>(charging_.size()); }
  std::size_t waiting() const { return waiting_.size(); }
  const std::vector<std::string>& charging() const { return charging_; }

 private:
  int chargers_;
  std::vector<std::string> charging_;  // the cars on a charger
  std::deque<std::string> waiting_;    // in order of arrival
};

}  // namespace ergopark::sumo
