#include "policy/registry.hpp"

#include <array>

namespace ergopark::policy {

std::span<const Registration> registry() {
  static constexpr std::array<Registration, 4> kPolicies{
      {{"fixed", parse_fixed}, {"band", parse_band}, {"cbd_price", parse_cbd_price}, {"cbd_relief", parse_cbd_relief}}};
  return kPolicies;
}

std::optional<std::vector<double>> incentives(scenario::MapReader& entry, std::string_view key,
                                              const Context& context, bool required) {
  const YAML::Node node = entry.child(key, required);
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar() && node.Scalar() == "auto") return context.operating_incentive();
  if (const auto one = scenario::as_number(node)) return std::vector<double>(context.suburbs.size(), *one);
  if (!node.IsMap()) {
    entry.report(key, "expected auto, a number or {suburb: incentive}, found " + scenario::describe(node));
    return std::nullopt;
  }
  scenario::MapReader values(entry.diagnostics(), node, entry.key_path(key));
  std::vector<double> out;
  for (const auto& suburb : context.suburbs) out.push_back(values.number(suburb, true).value_or(0.0));
  const std::size_t before = entry.diagnostics().size();
  values.finish();
  if (entry.diagnostics().size() != before) return std::nullopt;
  return out;
}

}  // namespace ergopark::policy
