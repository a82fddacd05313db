#pragma once
// A constant incentive per suburb, whatever is measured: `none` (all zero) or `fixed` (given values, or
// `auto`: pi*, the incentives at which the drivers' logit model meets the references, as `check`
// computes them). The rule a city without feedback would use; exact only while the model is.
#include "policy/policy.hpp"

#include <vector>

namespace ergopark::policy {

class FixedPolicy final : public Policy {
 public:
  explicit FixedPolicy(std::vector<double> incentive, std::string origin = "given");

  const std::vector<double>& incentive() const { return incentive_; }
  void act(std::size_t k, const Inputs& in, std::span<const double> x, std::span<double> x_next,
           std::span<double> offer) const override;
  bool linear_time_invariant() const override { return true; }  // a constant: trivially stable
  std::string describe() const override;

 private:
  std::vector<double> incentive_;
  std::string origin_;
};

}  // namespace ergopark::policy

