#include "control/controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace ergopark::control {

Controller::Controller(StateSpace system, std::optional<Limits> limits)
    : system_(std::move(system)), limits_(limits) {
  if (limits_ && !(limits_->min <= limits_->max))
    throw std::invalid_argument("controller: limits need min <= max");
  if (limits_ && system_.is_strictly_proper())
    throw std::invalid_argument("controller: limits need a controller with direct feedthrough (D != 0)");
}

double Controller::step(std::span<const double> x, double error, std::span<double> x_next) const {
  const double raw = system_.output(x, error);
  if (!limits_) {
    system_.next_state(x, error, x_next);
    return raw;
  }
  const double limited = std::clamp(raw, limits_->min, limits_->max);
  system_.next_state(x, error + (limited - raw) / system_.feedthrough(), x_next);
  return limited;
}

}  // namespace ergopark::control
