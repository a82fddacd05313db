#include "policy/fixed.hpp"

#include "policy/registry.hpp"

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

namespace ergopark::policy {

std::shared_ptr<const Policy> parse_fixed(scenario::MapReader& entry, const Context& context) {
  const bool automatic = entry.has("incentive") && entry.node()["incentive"].IsScalar() &&
                         entry.node()["incentive"].Scalar() == "auto";
  const auto values = incentives(entry, "incentive", context, true);
  if (!values) return nullptr;
  return std::make_shared<FixedPolicy>(*values, automatic ? "auto: pi* of the logit model" : "given");
}

}  // namespace ergopark::policy
