#pragma once
// An occupancy-band rule in the manner of SFpark: each suburb's incentive steps by +-step when its
// filtered occupancy leaves a band around the reference, at most once every `every` steps, within
// limits. Below r (1 - band) the suburb is under-used and its incentive rises by `step`; above
// r (1 + band) it falls by `step`; inside the band nothing changes. (SFpark itself raised meter prices by
// 0.25/h above 80 % occupancy, lowered them by 0.25 in 30-60 % and by 0.50 below 30 %, about every two
// months, capped at 8/h.) Nonlinear and time-varying: Theorem 1 does not cover it.
#include "control/controller.hpp"
#include "policy/policy.hpp"

#include <vector>

namespace ergopark::policy {

struct BandRule {
  double band = 0.1;           // half-width, a fraction of the reference
  double step = 0.25;          // incentive change per adjustment
  std::size_t every = 1;       // steps between adjustments, at least 1
  control::Limits limits{0.0, 10.0};
  std::vector<double> initial;  // the incentives it starts from, per suburb
};

// One channel of a band rule: the value in force x[0] (and the steps since it last changed, x[1]) moves
// by `rise` (+-rule.step: the sign says which side of the band raises it) when `measured` is below
// r (1 - band), by -rise above r (1 + band), at most every rule.every steps, within the limits. Returns
// the value for this step; writes the channel's next state into x_next.
// A channel's first state: `initial` within the limits, and free to adjust at once.
void band_start(const BandRule& rule, double initial, std::span<double> x);
double band_step(const BandRule& rule, double rise, double measured, double reference, std::span<const double> x,
                 std::span<double> x_next);

class BandPolicy final : public Policy {
 public:
  // Throws std::invalid_argument for band < 0, step <= 0, every = 0 or limits with min > max.
  explicit BandPolicy(BandRule rule);

  // State: per suburb the incentive in force and the steps since it last changed (band_step's channel).
  std::size_t nstates() const override { return 2 * rule_.initial.size(); }
  void initial_state(std::span<double> x) const override;
  void act(std::size_t k, const Inputs& in, std::span<const double> x, std::span<double> x_next,
           std::span<double> offer) const override;
  bool linear_time_invariant() const override { return false; }
  std::string describe() const override;

 private:
  BandRule rule_;
};

}  // namespace ergopark::policy

