#pragma once
// Reading the policies a scenario's `policies:` list may name, by type, each with the function that
// builds it from its entry (the policies themselves are src/policy/'s blocks, which know no YAML).
// `controlled` (the suburbs' own controllers) and `none` need no entry.
//
// Adding a policy: its class in src/policy/, its `parse_*` reader and one line of the registry in
// src/scenario/policies.cpp, and its tests.
#include "control/controller.hpp"
#include "policy/policy.hpp"
#include "scenario/yaml_reader.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::scenario {

// Where the drivers' model puts the City along an actuator: the scale u* of a direction of the offer at
// which E[y_C] meets the City's reference (if it can within the limits), and dE[y_C]/du there.
struct CityPoint {
  double scale = 0.0;
  double slope = 0.0;
  bool reachable = false;
};

// What a policy's parameters may be computed from (each function evaluated only when asked).
struct PolicyContext {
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
using PolicyParse = std::shared_ptr<const policy::Policy> (*)(MapReader& entry, const PolicyContext& context);

struct PolicyRegistration {
  const char* type;
  PolicyParse parse;
};
// The registered readers, one per policy type: fixed, band, cbd_price, cbd_relief.
std::span<const PolicyRegistration> policy_registry();

}  // namespace ergopark::scenario
