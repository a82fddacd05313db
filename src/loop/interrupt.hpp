#pragma once
// Cooperative interruption: a signal handler (or a test) requests a stop; long loops check it often
// (every step, and every SUMO step) and throw Interrupted, which the ensemble turns into a clean stop
// that keeps every batch already merged.
#include <exception>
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
// Whether a stopped run's exception is an Interrupted (a stop asked for) rather than a failure.
bool is_interrupted(const std::exception_ptr& e);

}  // namespace ergopark::loop
