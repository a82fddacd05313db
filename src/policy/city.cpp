#include "policy/city.hpp"

#include "policy/registry.hpp"
#include "scenario/blocks.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace ergopark::policy {

CityPolicy::CityPolicy(CityLaw law, std::vector<double> split, std::size_t num_suburbs)
    : law_(std::move(law)), split_(std::move(split)), num_suburbs_(num_suburbs) {
  if (!split_.empty()) {
    if (split_.size() != num_suburbs_ || std::any_of(split_.begin(), split_.end(), [](double w) { return !(w >= 0.0); }) ||
        std::abs(std::accumulate(split_.begin(), split_.end(), 0.0) - 1.0) > 1e-9)
      throw std::invalid_argument("city policy: the split needs one weight >= 0 per suburb, summing to 1");
  }
  if (const auto* rule = std::get_if<BandRule>(&law_); rule && rule->initial.size() != 1)
    throw std::invalid_argument("city policy: a band rule on the City starts from one value");
}

std::size_t CityPolicy::nstates() const {
  if (const auto* c = std::get_if<control::Controller>(&law_)) return c->nstates();
  return 2;  // band_step's channel: the value in force, steps since it changed
}

void CityPolicy::initial_state(std::span<double> x) const {
  std::fill(x.begin(), x.end(), 0.0);
  if (const auto* rule = std::get_if<BandRule>(&law_)) band_start(*rule, rule->initial[0], x);
}

void CityPolicy::act(std::size_t /*k*/, const Inputs& in, std::span<const double> x, std::span<double> x_next,
                     std::span<double> offer) const {
  double u = 0.0;
  if (const auto* c = std::get_if<control::Controller>(&law_)) {
    u = c->step(x, in.city_filtered - in.city_reference, x_next);
  } else {
    // Above the band the City is over-used: the actuation rises (band_step raises below the band, so
    // the rise is given negative).
    const auto& rule = std::get<BandRule>(law_);
    u = band_step(rule, -rule.step, in.city_filtered, in.city_reference, x, x_next);
  }
  if (split_.empty()) {
    offer[num_suburbs_] = u;
  } else {
    for (std::size_t j = 0; j < num_suburbs_; ++j) offer[j] = split_[j] * u;
  }
}

std::string CityPolicy::describe() const {
  const std::string actuator = split_.empty() ? "the City's parking fee"
                                              : fmt::format("incentives split {:.3g} across the suburbs", fmt::join(split_, " / "));
  if (const auto* c = std::get_if<control::Controller>(&law_)) {
    const auto& l = c->limits();
    return fmt::format("holds the City at its reference through {}: an LTI controller on its excess (feedforward {:.4g}{})",
                       actuator, c->offset(), l ? fmt::format(", within [{:.3g}, {:.3g}]", l->min, l->max) : "");
  }
  const auto& r = std::get<BandRule>(law_);
  return fmt::format("holds the City at its reference through {}: +-{:.3g} when outside r x (1 +- {:.3g}), at most every "
                     "{} steps, within [{:.3g}, {:.3g}] (not LTI: outside Theorem 1)",
                     actuator, r.step, r.band, r.every, r.limits.min, r.limits.max);
}

}  // namespace ergopark::policy

namespace ergopark::policy {
namespace {

// `controller: auto`: the tuner's recipe on the City's one loop. A lag with alpha 0 and beta 0.98 about
// the feedforward u* (where the model's City meets its reference), its gain set for a loop gain
// kappa |dE[y_C]/du| of 0.5: well inside the stable range (0, 2), fast enough to settle in a few steps.
constexpr double kAutoBeta = 0.98;
constexpr double kAutoLoopGain = 0.5;
constexpr control::Limits kAutoLimits{0.0, 1e3};

std::shared_ptr<const Policy> parse_city(scenario::MapReader& entry, const Context& context, bool price) {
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
  std::optional<CityLaw> law;
  if (controller.IsDefined() == rule.IsDefined()) {
    entry.report("type", "expected either controller: (an LTI law, or auto) or rule: (a band rule)");
  } else if (rule.IsDefined()) {
    scenario::MapReader rm(d, rule, entry.key_path("rule"));
    BandRule band = read_band_rule(rm);
    band.initial = {rm.number("initial", false).value_or(0.0)};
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
    scenario::MapReader cm(d, controller, entry.key_path("controller"));
    auto block = scenario::read_controller(cm);
    cm.finish();
    std::optional<control::Limits> limits;
    if (YAML::Node l = entry.child("limits", false); l.IsDefined()) {
      scenario::MapReader lm(d, l, entry.key_path("limits"));
      limits = scenario::read_limits(lm);
      lm.finish();
      if (block && block->system.is_strictly_proper())
        entry.report("limits", "limits need a controller with direct feedthrough (D != 0) for anti-windup");
    }
    if (block && scenario::check_stability(entry, "controller", block->system, false) && d.size() == before)
      law = control::Controller(block->system, limits, block->feedforward);
  }
  if (d.size() != before || !law) return nullptr;
  return std::make_shared<CityPolicy>(std::move(*law), std::move(split), m);
}

}  // namespace

std::shared_ptr<const Policy> parse_cbd_price(scenario::MapReader& entry, const Context& context) {
  return parse_city(entry, context, true);
}

std::shared_ptr<const Policy> parse_cbd_relief(scenario::MapReader& entry, const Context& context) {
  return parse_city(entry, context, false);
}

}  // namespace ergopark::policy
