#include "policy/band.hpp"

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
