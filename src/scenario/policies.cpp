#include "scenario/policies.hpp"

#include "choice/response.hpp"
#include "design/operating_point.hpp"
#include "policy/band.hpp"
#include "policy/city.hpp"
#include "policy/fixed.hpp"
#include "policy/lti.hpp"
#include "scenario/blocks.hpp"
#include "scenario/sections.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <numeric>

namespace ergopark::scenario {
namespace {

// Per-suburb incentives at `key`: `auto` (pi*), one number for every suburb, or {suburb: value}.
std::optional<std::vector<double>> incentives(MapReader& entry, std::string_view key, const PolicyContext& context,
                                              bool required) {
  const YAML::Node node = entry.child(key, required);
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsScalar() && node.Scalar() == "auto") return context.operating_incentive();
  if (const auto one = as_number(node)) return std::vector<double>(context.suburbs.size(), *one);
  if (!node.IsMap()) {
    entry.report(key, "expected auto, a number or {suburb: incentive}, found " + describe(node));
    return std::nullopt;
  }
  MapReader values(entry.diagnostics(), node, entry.key_path(key));
  std::vector<double> out;
  for (const auto& suburb : context.suburbs) out.push_back(values.number(suburb, true).value_or(0.0));
  const std::size_t before = entry.diagnostics().size();
  values.finish();
  if (entry.diagnostics().size() != before) return std::nullopt;
  return out;
}

// {type: fixed, incentive}
std::shared_ptr<const policy::Policy> parse_fixed(MapReader& entry, const PolicyContext& context) {
  const bool automatic = entry.has("incentive") && entry.node()["incentive"].IsScalar() &&
                         entry.node()["incentive"].Scalar() == "auto";
  const auto values = incentives(entry, "incentive", context, true);
  if (!values) return nullptr;
  return std::make_shared<policy::FixedPolicy>(*values, automatic ? "auto: pi* of the logit model" : "given");
}

// band, step, every and limits from a policy's entry (defaults as in BandRule); `initial` is the caller's.
policy::BandRule read_band_rule(MapReader& entry) {
  policy::BandRule rule;
  rule.band = entry.number("band", false).value_or(rule.band);
  entry.check("band", rule.band >= 0.0, "a band >= 0 (a fraction of the reference)", rule.band);
  rule.step = entry.number("step", false).value_or(rule.step);
  entry.check("step", rule.step > 0.0, "a step > 0", rule.step);
  rule.every = entry.count("every", false, {1, io::kSteps.max, "steps between adjustments"}).value_or(1);
  if (YAML::Node l = entry.child("limits", false); l.IsDefined()) {
    MapReader lm(entry.diagnostics(), l, entry.key_path("limits"));
    rule.limits = read_limits(lm).value_or(rule.limits);
    lm.finish();
  }
  return rule;
}

// An `initial` incentive outside the rule's limits would start clamped, silently.
void check_initial(MapReader& entry, const policy::BandRule& rule, const std::vector<std::string>& names) {
  for (std::size_t j = 0; j < rule.initial.size(); ++j)
    if (!(rule.initial[j] >= rule.limits.min && rule.initial[j] <= rule.limits.max))
      entry.report("initial", fmt::format("expected an incentive within the limits [{}, {}], found {} for {}", rule.limits.min,
                                          rule.limits.max, rule.initial[j], names[j]));
}

// {type: band, band, step, every, limits, initial}
std::shared_ptr<const policy::Policy> parse_band(MapReader& entry, const PolicyContext& context) {
  const std::size_t before = entry.diagnostics().size();
  policy::BandRule rule = read_band_rule(entry);
  if (entry.has("initial")) {
    if (auto initial = incentives(entry, "initial", context, true)) rule.initial = *initial;
    check_initial(entry, rule, context.suburbs);
  } else {
    rule.initial = context.operating_incentive();
  }
  if (entry.diagnostics().size() != before) return nullptr;
  return std::make_shared<policy::BandPolicy>(std::move(rule));
}

// `controller: auto`: the tuner's recipe on the City's one loop. A lag with alpha 0 and beta 0.98 about
// the feedforward u* (where the model's City meets its reference), its gain set for a loop gain
// kappa |dE[y_C]/du| of 0.5: well inside the stable range (0, 2), fast enough to settle in a few steps.
constexpr double kAutoBeta = 0.98;
constexpr double kAutoLoopGain = 0.5;
constexpr control::Limits kAutoLimits{0.0, 1e3};

std::shared_ptr<const policy::Policy> parse_city(MapReader& entry, const PolicyContext& context, bool price) {
  auto& d = entry.diagnostics();
  const std::size_t before = d.size();
  const std::size_t m = context.suburbs.size();
  if (!context.city_reference)
    entry.report("type", fmt::format("a {} policy regulates the City: give it a reference (city: {{name: ..., "
                                     "reference: vehicles}} or share:)",
                                     price ? "cbd_price" : "cbd_relief"));
  // The actuator's direction in the offer (M + 1): the fee, or the split of incentives.
  std::vector<double> split;
  if (!price) {
    const YAML::Node node = entry.child("split", false);
    if (!node.IsDefined() || (node.IsScalar() && node.Scalar() == "jacobian")) {
      if (context.city_reference) {
        // Where a unit of incentive takes the most drivers out of the City, at no incentives.
        const std::vector<double> slope = context.city_sensitivity();
        for (std::size_t j = 0; j < m; ++j) split.push_back(std::max(0.0, -slope[j]));
      }
    } else if (auto given = incentives(entry, "split", context, true)) {
      split = *given;
      for (std::size_t j = 0; j < m; ++j)
        if (!(split[j] >= 0.0)) entry.report("split", fmt::format("expected weights >= 0, found {} for {}", split[j], context.suburbs[j]));
      // A given split is the shares paid; one that does not sum to 1 is a typo, not something to rescale.
      if (const double sum = std::accumulate(split.begin(), split.end(), 0.0); std::abs(sum - 1.0) > 1e-6)
        entry.report("split", fmt::format("expected shares summing to 1 (or split: jacobian), found {} summing to {}",
                                          fmt::join(split, " + "), sum));
    }
    const double total = std::accumulate(split.begin(), split.end(), 0.0);
    if (context.city_reference && !(total > 0.0)) entry.report("split", "expected weights with a positive sum");
    for (double& w : split) w = total > 0.0 ? w / total : 0.0;
  }
  std::vector<double> direction(m + 1, 0.0);
  if (price) direction[m] = 1.0;
  else std::copy(split.begin(), split.end(), direction.begin());

  const YAML::Node controller = entry.child("controller", false);
  const YAML::Node rule = entry.child("rule", false);
  std::optional<policy::CityLaw> law;
  if (controller.IsDefined() == rule.IsDefined()) {
    entry.report("type", "expected either controller: (an LTI law, or auto) or rule: (a band rule)");
  } else if (rule.IsDefined()) {
    MapReader rm(d, rule, entry.key_path("rule"));
    policy::BandRule band = read_band_rule(rm);
    band.initial = {rm.number("initial", false).value_or(0.0)};
    if (rm.has("initial")) check_initial(rm, band, {"the City"});
    rm.finish();
    law = band;
  } else if (controller.IsScalar() && controller.Scalar() == "auto") {
    if (context.city_reference) {
      const CityPoint point = context.city_point(direction, kAutoLimits);
      if (!point.reachable)
        entry.report("controller", fmt::format("expected a City reference the model can reach along this actuator "
                                               "within [{}, {}], found {}",
                                               kAutoLimits.min, kAutoLimits.max, *context.city_reference));
      else if (!(point.slope < 0.0))
        entry.report("controller", "expected an actuator that moves drivers out of the City (the model's slope is not negative)");
      else
        law = control::Controller(control::lag_controller(0.0, kAutoBeta, kAutoLoopGain / -point.slope), kAutoLimits,
                                  point.scale);
    }
  } else {
    MapReader cm(d, controller, entry.key_path("controller"));
    auto block = read_controller(cm);
    cm.finish();
    std::optional<control::Limits> limits;
    if (YAML::Node l = entry.child("limits", false); l.IsDefined()) {
      MapReader lm(d, l, entry.key_path("limits"));
      limits = read_limits(lm);
      lm.finish();
      if (block && block->system.is_strictly_proper())
        entry.report("limits", "limits need a controller with direct feedthrough (D != 0) for anti-windup");
    }
    if (block && check_stability(entry, "controller", block->system, false) && d.size() == before)
      law = control::Controller(block->system, limits, block->feedforward);
  }
  if (d.size() != before || !law) return nullptr;
  return std::make_shared<policy::CityPolicy>(std::move(*law), std::move(split), m);
}


// {type: cbd_price, controller | rule, limits}
std::shared_ptr<const policy::Policy> parse_cbd_price(MapReader& entry, const PolicyContext& context) {
  return parse_city(entry, context, true);
}

// {type: cbd_relief, controller | rule, limits, split}
std::shared_ptr<const policy::Policy> parse_cbd_relief(MapReader& entry, const PolicyContext& context) {
  return parse_city(entry, context, false);
}

}  // namespace

std::span<const PolicyRegistration> policy_registry() {
  static constexpr std::array<PolicyRegistration, 4> kPolicies{
      {{"fixed", parse_fixed}, {"band", parse_band}, {"cbd_price", parse_cbd_price}, {"cbd_relief", parse_cbd_relief}}};
  return kPolicies;
}

namespace sections {

// `policies:`: each entry {name, type, ...parameters}, built by its type's registered parser.
void parse_policies(MapReader& top, Scenario& s) {
  Diagnostics& d = top.diagnostics();
  std::vector<control::Controller> controllers;
  for (const auto& sub : s.suburbs) controllers.push_back(sub.control.controller);
  s.policies.push_back({"controlled", std::make_shared<policy::LtiPolicy>(std::move(controllers))});
  s.policies.push_back({"none", std::make_shared<policy::FixedPolicy>(std::vector<double>(s.suburbs.size(), 0.0),
                                                                      "no incentives")});
  const YAML::Node list = top.child("policies", false);
  if (!list.IsDefined()) return;
  if (!list.IsSequence()) {
    top.report("policies", "expected a list of {name, type, ...}, found " + describe(list));
    return;
  }
  std::optional<std::vector<double>> operating;
  std::optional<choice::Population> population;
  const auto drivers = [&]() -> const choice::Population& {
    if (!population) population = s.population();
    return *population;
  };
  const PolicyContext context{
      s.suburb_names(),
      [&] {
        if (!operating) operating = design::operating_point(drivers(), s.references(), s.incentive_limits()).incentive;
        return *operating;
      },
      s.city_control.reference,
      [&] {
        const std::vector<double> none(s.suburbs.size() + 1, 0.0);
        const Eigen::VectorXd row = choice::response(drivers(), none).jacobian.row(static_cast<Eigen::Index>(s.suburbs.size()));
        return std::vector<double>(row.begin(), row.end());
      },
      [&](std::span<const double> direction, control::Limits limits) {
        const design::CityOperatingPoint p =
            design::city_operating_point(drivers(), direction, *s.city_control.reference, limits);
        return CityPoint{p.scale, p.slope, p.reached};
      }};
  for (std::size_t i = 0; i < list.size(); ++i) {
    MapReader entry(d, list[i], fmt::format("policies[{}]", i));
    if (!entry.ok()) continue;
    const std::string name = name_of(entry).value_or("");
    const bool taken = std::any_of(s.policies.begin(), s.policies.end(), [&](const auto& p) { return p.name == name; });
    if (!name.empty() && taken)
      entry.report("name", fmt::format("expected a policy name not used before ({} are built in), found '{}'",
                                       "controlled and none", name));
    const std::string type = entry.text("type", true).value_or("");
    const auto registered = policy_registry();
    const auto it = std::find_if(registered.begin(), registered.end(), [&](const auto& r) { return type == r.type; });
    std::shared_ptr<const policy::Policy> built;
    if (it != registered.end()) {
      built = it->parse(entry, context);
    } else if (entry.has("type")) {
      std::vector<std::string> types;
      for (const auto& r : registered) types.emplace_back(r.type);
      entry.report("type", fmt::format("expected one of {}, found '{}'", fmt::join(types, ", "), type));
    }
    entry.finish();
    if (built && !taken && !name.empty()) s.policies.push_back({name, std::move(built)});
  }
}

}  // namespace sections

}  // namespace ergopark::scenario
