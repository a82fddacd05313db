#include "policy/fixed.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

namespace ergopark::policy {

FixedPolicy::FixedPolicy(std::vector<double> incentive, std::string origin)
    : incentive_(std::move(incentive)), origin_(std::move(origin)) {}

void FixedPolicy::act(std::size_t /*k*/, const Inputs& /*in*/, std::span<const double> /*x*/,
                      std::span<double> /*x_next*/, std::span<double> offer) const {
  std::copy(incentive_.begin(), incentive_.end(), offer.begin());
}

std::string FixedPolicy::describe() const {
  return fmt::format("a constant incentive ({}): {:.4g}", origin_, fmt::join(incentive_, ", "));
}

}  // namespace ergopark::policy
