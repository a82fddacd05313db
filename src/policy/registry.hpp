#pragma once
// The policies a scenario's `policies:` list may name, by type, each with the function that builds it
// from its entry. `controlled` (the suburbs' own controllers) and `none` need no entry.
#include "policy/policy.hpp"
#include "scenario/yaml_reader.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::policy {

struct Context {
  std::vector<std::string> suburbs;
  // pi*, where the drivers' logit model meets the references (computed when a policy asks for `auto`).
  std::function<std::vector<double>()> operating_incentive;
};

// Reads a policy's parameters from its entry (name and type already read); reports every problem
// through the map's diagnostics and returns nullptr if there was one.
using Parse = std::shared_ptr<const Policy> (*)(scenario::MapReader& entry, const Context& context);

// The registered parsers, one per policy type (each defined beside its policy).
std::shared_ptr<const Policy> parse_fixed(scenario::MapReader& entry, const Context& context);  // {type: fixed, incentive}
std::shared_ptr<const Policy> parse_band(scenario::MapReader& entry, const Context& context);   // {type: band, band, step, ...}

struct Registration {
  const char* type;
  Parse parse;
};
std::span<const Registration> registry();

// Per-suburb incentives at `key`: `auto` (pi*), one number for every suburb, or {suburb: value}.
std::optional<std::vector<double>> incentives(scenario::MapReader& entry, std::string_view key,
                                              const Context& context, bool required);

}  // namespace ergopark::policy
