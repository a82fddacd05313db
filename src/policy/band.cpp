#include "policy/band.hpp"

#include "policy/registry.hpp"
#include "scenario/blocks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace ergopark::policy {

BandPolicy::BandPolicy(BandRule rule) : rule_(std::move(rule)) {
  if (!(rule_.band >= 0.0)) throw std::invalid_argument("band rule: band must be >= 0");
  if (!(rule_.step > 0.0)) throw std::invalid_argument("band rule: step must be > 0");
  if (rule_.every == 0) throw std::invalid_argument("band rule: every must be at least 1 step");
  if (!(rule_.limits.min <= rule_.limits.max)) throw std::invalid_argument("band rule: limits need min <= max");
}

void band_start(const BandRule& rule, double initial, std::span<double> x) {
  x[0] = std::clamp(initial, rule.limits.min, rule.limits.max);
  x[1] = static_cast<double>(rule.every);
}

void BandPolicy::initial_state(std::span<double> x) const {
  for (std::size_t j = 0; j < rule_.initial.size(); ++j) band_start(rule_, rule_.initial[j], x.subspan(2 * j, 2));
}

double band_step(const BandRule& rule, double rise, double measured, double reference, std::span<const double> x,
                 std::span<double> x_next) {
  double value = x[0];
  double since = x[1];
  double change = 0.0;
  if (measured < reference * (1.0 - rule.band)) change = rise;
  else if (measured > reference * (1.0 + rule.band)) change = -rise;
  if (change != 0.0 && since >= static_cast<double>(rule.every)) {
    value = std::clamp(value + change, rule.limits.min, rule.limits.max);
    since = 0.0;
  }
  x_next[0] = value;
  x_next[1] = since + 1.0;
  return value;
}

void BandPolicy::act(std::size_t /*k*/, const Inputs& in, std::span<const double> x, std::span<double> x_next,
                     std::span<double> offer) const {
  // Below the band a suburb is under-used: its incentive rises.
  for (std::size_t j = 0; j < rule_.initial.size(); ++j)
    offer[j] = band_step(rule_, rule_.step, in.filtered[j], in.reference[j], x.subspan(2 * j, 2), x_next.subspan(2 * j, 2));
}

std::string BandPolicy::describe() const {
  return fmt::format("occupancy-band rule: +-{:.3g} when outside r x (1 +- {:.3g}), at most every {} steps, "
                     "within [{:.3g}, {:.3g}] (not LTI: outside Theorem 1)",
                     rule_.step, rule_.band, rule_.every, rule_.limits.min, rule_.limits.max);
}

}  // namespace ergopark::policy

namespace ergopark::policy {

BandRule read_band_rule(scenario::MapReader& entry) {
  BandRule rule;
  rule.band = entry.number("band", false).value_or(rule.band);
  entry.check("band", rule.band >= 0.0, "a band >= 0 (a fraction of the reference)", rule.band);
  rule.step = entry.number("step", false).value_or(rule.step);
  entry.check("step", rule.step > 0.0, "a step > 0", rule.step);
  const long long every = entry.integer("every", false).value_or(1);
  entry.check("every", every >= 1, "at least 1 step between adjustments", static_cast<double>(every));
  rule.every = static_cast<std::size_t>(std::max(every, 1LL));
  if (YAML::Node l = entry.child("limits", false); l.IsDefined()) {
    scenario::MapReader lm(entry.diagnostics(), l, entry.key_path("limits"));
    rule.limits = scenario::read_limits(lm).value_or(rule.limits);
    lm.finish();
  }
  return rule;
}

std::shared_ptr<const Policy> parse_band(scenario::MapReader& entry, const Context& context) {
  const std::size_t before = entry.diagnostics().size();
  BandRule rule = read_band_rule(entry);
  if (entry.has("initial")) {
    if (auto initial = incentives(entry, "initial", context, true)) rule.initial = *initial;
  } else {
    rule.initial = context.operating_incentive();
  }
  if (entry.diagnostics().size() != before) return nullptr;
  return std::make_shared<BandPolicy>(std::move(rule));
}

}  // namespace ergopark::policy
