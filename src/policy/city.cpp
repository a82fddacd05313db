#include "policy/city.hpp"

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
