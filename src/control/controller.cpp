#include "control/controller.hpp"

#include <algorithm>
#include <stdexcept>

namespace ergopark::control {

Controller::Controller(StateSpace system, std::optional<Limits> limits, double offset)
    : system_(std::move(system)), limits_(limits), offset_(offset) {
  if (limits_ && !(limits_->min <= limits_->max))
    throw std::invalid_argument("controller: limits need min <= max");
  if (limits_ && system_.is_strictly_proper())
    throw std::invalid_argument("controller: limits need a controller with direct feedthrough (D != 0)");
}

Controller Controller::constant(double offset) {
  return Controller(StateSpace(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                               Eigen::MatrixXd::Zero(1, 1)),
                    std::nullopt, offset);
}

double Controller::step(std::span<const double> x, double error, std::span<double> x_next) const {
  const double raw = offset_ + system_.output(x, error);
  if (!limits_) {
    system_.next_state(x, error, x_next);
    return raw;
  }
  const double limited = std::clamp(raw, limits_->min, limits_->max);
  system_.next_state(x, error + (limited - raw) / system_.feedthrough(), x_next);
  return limited;
}

}  // namespace ergopark::control
