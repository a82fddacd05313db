#pragma once
// The policies a scenario's `policies:` list may name, by type, each with the function that builds it
// from its entry. `controlled` (the suburbs' own controllers) and `none` need no entry.
#include "control/controller.hpp"
#include "policy/policy.hpp"
#include "scenario/yaml_reader.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::policy {

// Where the drivers' model puts the City along an actuator: the scale u* of a direction of the offer at
// which E[y_C] meets the City's reference (if it can within the limits), and dE[y_C]/du there.
struct CityPoint {
  double scale = 0.0;
  double slope = 0.0;
  bool reachable = false;
};

// What a policy's parameters may be computed from (each function evaluated only when asked).
struct Context {
  std::vector<std::string> suburbs;
  // pi*, where the drivers' logit model meets the references (computed when a policy asks for `auto`).
  std::function<std::vector<double>()> operating_incentive;
  std::optional<double> city_reference;  // r_C at step 0, if the scenario sets it
  // dE[y_C]/d offer (M + 1) at no incentives and the City's fee as it is.
  std::function<std::vector<double>()> city_sensitivity;
  std::function<CityPoint(std::span<const double> direction, control::Limits limits)> city_point;
};

// Reads a policy's parameters from its entry (name and type already read); reports every problem
// through the map's diagnostics and returns nullptr if there was one.
using Parse = std::shared_ptr<const Policy> (*)(scenario::MapReader& entry, const Context& context);

// The registered parsers, one per policy type (each defined beside its policy).
std::shared_ptr<const Policy> parse_fixed(scenario::MapReader& entry, const Context& context);  // {type: fixed, incentive}
std::shared_ptr<const Policy> parse_band(scenario::MapReader& entry, const Context& context);   // {type: band, band, step, ...}
std::shared_ptr<const Policy> parse_cbd_price(scenario::MapReader& entry, const Context& context);   // {type: cbd_price, ...}
std::shared_ptr<const Policy> parse_cbd_relief(scenario::MapReader& entry, const Context& context);  // {type: cbd_relief, ...}

struct Registration {
  const char* type;
  Parse parse;
};
std::span<const Registration> registry();

// Per-suburb incentives at `key`: `auto` (pi*), one number for every suburb, or {suburb: value}.
std::optional<std::vector<double>> incentives(scenario::MapReader& entry, std::string_view key,
                                              const Context& context, bool required);

}  // namespace ergopark::policy
