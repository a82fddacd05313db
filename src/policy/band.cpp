#include "policy/band.hpp"

#include "policy/registry.hpp"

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

void BandPolicy::initial_state(std::span<double> x) const {
  const std::size_t m = rule_.initial.size();
  for (std::size_t j = 0; j < m; ++j) {
    x[j] = std::clamp(rule_.initial[j], rule_.limits.min, rule_.limits.max);
    x[m + j] = static_cast<double>(rule_.every);  // free to adjust at once
  }
}

void BandPolicy::act(std::size_t /*k*/, const Inputs& in, std::span<const double> x, std::span<double> x_next,
                     std::span<double> incentive) const {
  const std::size_t m = rule_.initial.size();
  for (std::size_t j = 0; j < m; ++j) {
    double pi = x[j];
    double since = x[m + j];
    const double r = in.reference[j];
    double change = 0.0;
    if (in.filtered[j] < r * (1.0 - rule_.band)) change = rule_.step;
    else if (in.filtered[j] > r * (1.0 + rule_.band)) change = -rule_.step;
    if (change != 0.0 && since >= static_cast<double>(rule_.every)) {
      pi = std::clamp(pi + change, rule_.limits.min, rule_.limits.max);
      since = 0.0;
    }
    incentive[j] = pi;
    x_next[j] = pi;
    x_next[m + j] = since + 1.0;
  }
}

std::string BandPolicy::describe() const {
  return fmt::format("occupancy-band rule: +-{:.3g} when outside r x (1 +- {:.3g}), at most every {} steps, "
                     "within [{:.3g}, {:.3g}] (not LTI: outside Theorem 1)",
                     rule_.step, rule_.band, rule_.every, rule_.limits.min, rule_.limits.max);
}

}  // namespace ergopark::policy

namespace ergopark::policy {

std::shared_ptr<const Policy> parse_band(scenario::MapReader& entry, const Context& context) {
  const std::size_t before = entry.diagnostics().size();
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
    rule.limits.min = lm.number("min", true).value_or(0.0);
    rule.limits.max = lm.number("max", true).value_or(0.0);
    lm.check("max", rule.limits.min <= rule.limits.max, fmt::format("max >= min = {}", rule.limits.min), rule.limits.max);
    lm.finish();
  }
  if (entry.has("initial")) {
    if (auto initial = incentives(entry, "initial", context, true)) rule.initial = *initial;
  } else {
    rule.initial = context.operating_incentive();
  }
  if (entry.diagnostics().size() != before) return nullptr;
  return std::make_shared<BandPolicy>(std::move(rule));
}

}  // namespace ergopark::policy
