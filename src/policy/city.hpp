#pragma once
// Policies that regulate the City's occupancy y_C to its reference r_C (the CBD relief target a planner
// actually has) instead of holding each suburb's count. One scalar law acts on the City's excess, its
// filtered occupancy above the reference,
//   x_C[k] = yhat_C[k] - r_C[k],      u[k] = L(x_C)[k],
// with L an LTI controller (lag, PI or state space, with feedforward u* and limits: Theorem 1 covers
// it) or a band rule (u steps up by `step` while yhat_C > r_C (1 + band), down below r_C (1 - band):
// SFpark's own price rule; not LTI). The law drives one actuator:
//   cbd_price   f[k]   = u[k]          the change of the City's parking fee (its utility weight gamma_C0 < 0)
//   cbd_relief  pi_j[k] = w_j u[k]     incentives at every suburb, split by weights w_j >= 0 (sum 1), given
//                                      or designed from the logit's Jacobian (w_j ~ -dE[y_C]/dpi_j)
// Both leave the suburbs' counts free: a suburb fills with whoever the City sheds.
#include "control/controller.hpp"
#include "policy/band.hpp"
#include "policy/policy.hpp"

#include <variant>
#include <vector>

namespace ergopark::policy {

using CityLaw = std::variant<control::Controller, BandRule>;  // a BandRule here has one initial value

class CityPolicy final : public Policy {
 public:
  // An empty split prices the City (cbd_price); otherwise one weight per suburb, >= 0 and summing to 1.
  // Throws std::invalid_argument for a bad split or a band rule without exactly one initial value.
  CityPolicy(CityLaw law, std::vector<double> split, std::size_t num_suburbs);

  std::size_t nstates() const override;
  void initial_state(std::span<double> x) const override;
  void act(std::size_t k, const Inputs& in, std::span<const double> x, std::span<double> x_next,
           std::span<double> offer) const override;
  bool linear_time_invariant() const override { return std::holds_alternative<control::Controller>(law_); }
  bool regulates_city() const override { return true; }
  bool prices_city() const override { return split_.empty(); }
  std::string describe() const override;

 private:
  CityLaw law_;
  std::vector<double> split_;
  std::size_t num_suburbs_;
};

}  // namespace ergopark::policy
