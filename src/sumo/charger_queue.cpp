#include "sumo/charger_queue.hpp"

#include <algorithm>
#include <cassert>

namespace ergopark::sumo {

ChargerQueue::ChargerQueue(int chargers) : chargers_(chargers) { assert(chargers >= 1); }

void ChargerQueue::clear() {
  charging_.clear();
  waiting_.clear();
}

bool ChargerQueue::arrive(const std::string& car) {
  if (in_use() < chargers_) {
    charging_.push_back(car);
    return true;
  }
  waiting_.push_back(car);
  return false;
}

std::optional<std::string> ChargerQueue::release(const std::string& car) {
  const auto it = std::find(charging_.begin(), charging_.end(), car);
  assert(it != charging_.end());
  charging_.erase(it);
  if (waiting_.empty()) return std::nullopt;
  std::string next = std::move(waiting_.front());
  waiting_.pop_front();
  charging_.push_back(next);
  return next;
}

void ChargerQueue::withdraw(const std::string& car) {
  const auto it = std::find(waiting_.begin(), waiting_.end(), car);
  assert(it != waiting_.end());
  waiting_.erase(it);
}

}  // namespace ergopark::sumo
