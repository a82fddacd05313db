#pragma once
// The scenario's own controllers, one LTI system per suburb (control::Controller: lag, PI or any state
// space, with feedforward, limits and anti-windup): pi_j[k] = C_j(e_j)[k]. The policy `controlled`.
#include "control/controller.hpp"
#include "policy/policy.hpp"

#include <vector>

namespace ergopark::policy {

class LtiPolicy final : public Policy {
 public:
  explicit LtiPolicy(std::vector<control::Controller> controllers);

  const std::vector<control::Controller>& controllers() const { return controllers_; }
  std::size_t nstates() const override { return total_; }
  void act(std::size_t k, const Inputs& in, std::span<const double> x, std::span<double> x_next,
           std::span<double> offer) const override;
  bool linear_time_invariant() const override { return true; }
  std::string describe() const override;

 private:
  std::vector<control::Controller> controllers_;
  std::vector<std::size_t> offset_;
  std::size_t total_ = 0;
};

}  // namespace ergopark::policy
