#pragma once
// Cooperative interruption: a signal handler (or a test) requests a stop; long loops check it often
// (every step, and every SUMO step) and throw Interrupted, which the ensemble turns into a clean stop
// that keeps every batch already merged.
#include <stdexcept>

namespace ergopark::loop {

class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

void request_stop() noexcept;  // async-signal-safe
void clear_stop() noexcept;
bool stop_requested() noexcept;
inline void throw_if_stop_requested() {
  if (stop_requested()) throw Interrupted();
}

}  // namespace ergopark::loop
