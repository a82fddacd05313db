#pragma once
// A suburb authority's controller C_j: a StateSpace from error e to incentive pi, plus a constant
// offset (feedforward: the incentive offered at zero error; a fixed scheme is a zero system with an
// offset), optionally limited to [min, max]. Limits use anti-windup by conditioning (Hanus): when the
// output saturates, the state is
// advanced with the error that would have produced the saturated output,
//   e_c = e + (pi_sat - pi_raw) / D,
// so the controller's memory stays consistent with the incentive actually offered and it leaves the
// limit as soon as the error changes sign, instead of unwinding an accumulated excess.
#include "control/state_space.hpp"

#include <optional>
#include <span>

namespace ergopark::control {

struct Limits {
  double min = 0.0;
  double max = 0.0;
};

class Controller {
 public:
  // Throws std::invalid_argument if min > max, or if limits are given for a strictly proper system
  // (D = 0), whose output cannot be conditioned through its current input.
  explicit Controller(StateSpace system, std::optional<Limits> limits = std::nullopt, double offset = 0.0);

  // pi[k] = offset, whatever the error: a fixed incentive (0 for "no incentives").
  static Controller constant(double offset);

  const StateSpace& system() const { return system_; }
  const std::optional<Limits>& limits() const { return limits_; }
  double offset() const { return offset_; }  // pi at zero error and rest: the feedforward incentive
  std::size_t nstates() const { return system_.nstates(); }

  // pi[k] for error e[k] from state x; writes x[k+1] into x_next (no overlap).
  double step(std::span<const double> x, double error, std::span<double> x_next) const;

 private:
  StateSpace system_;
  std::optional<Limits> limits_;
  double offset_ = 0.0;
};

}  // namespace ergopark::control
