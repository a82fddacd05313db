#include "loop/feedback_loop.hpp"

#include "loop/interrupt.hpp"
#include "policy/lti.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ergopark::loop {

namespace {

std::shared_ptr<const policy::Policy> own_controllers(const std::vector<SuburbControl>& suburbs) {
  std::vector<control::Controller> controllers;
  for (const auto& s : suburbs) controllers.push_back(s.controller);
  return std::make_shared<policy::LtiPolicy>(std::move(controllers));
}

}  // namespace

FeedbackLoop::FeedbackLoop(std::vector<SuburbControl> suburbs) : FeedbackLoop(suburbs, own_controllers(suburbs)) {}

FeedbackLoop::FeedbackLoop(const std::vector<SuburbControl>& suburbs, std::shared_ptr<const policy::Policy> policy,
                           std::vector<ReferencesFrom> reference_changes, CityMeasurement city)
    : suburbs_(suburbs), policy_(std::move(policy)), city_(std::move(city)) {
  std::vector<double> initial;
  for (const auto& s : suburbs_) initial.push_back(s.reference);
  references_.push_back({0, std::move(initial), city_.reference.value_or(kNoReference)});
  for (auto& change : reference_changes) {
    if (change.reference.size() != suburbs_.size() || change.step <= references_.back().step)
      throw std::invalid_argument("feedback loop: reference changes need one reference per suburb, at increasing "
                                  "steps after 0");
    if (std::isnan(change.city) != !city_.reference)
      throw std::invalid_argument("feedback loop: a reference change must keep the City regulated or not, as at step 0");
    references_.push_back(std::move(change));
  }
  if (policy_->regulates_city() && !city_.reference)
    throw std::invalid_argument("feedback loop: the policy regulates the City's occupancy, which has no reference");
  total_states_ = policy_->nstates();
  const auto add_filter = [&](const control::StateSpace& filter, const std::string& where) {
    if (!filter.is_strictly_proper())
      throw std::invalid_argument("feedback loop: the filter of " + where + " has D != 0; filters must be strictly proper");
    filter_offset_.push_back(total_states_);
    total_states_ += filter.nstates();
  };
  for (std::size_t j = 0; j < suburbs_.size(); ++j) add_filter(suburbs_[j].filter, "suburb " + std::to_string(j));
  add_filter(city_.filter, "the City");
}

const ReferencesFrom& FeedbackLoop::in_force(std::size_t k) const {
  const auto after = std::upper_bound(references_.begin(), references_.end(), k,
                                      [](std::size_t step, const ReferencesFrom& r) { return step < r.step; });
  return *std::prev(after);
}

const control::StateSpace& FeedbackLoop::filter(std::size_t l) const {
  return l < suburbs_.size() ? suburbs_[l].filter : city_.filter;
}

LoopState FeedbackLoop::initial_state() const {
  const std::size_t m = suburbs_.size();
  LoopState state{std::vector<double>(total_states_, 0.0), std::vector<double>(total_states_, 0.0),
                  std::vector<double>(m + 1, 0.0), std::vector<double>(m + 1, 0.0), std::vector<double>(m + 1, 0.0),
                  {}};
  policy_->initial_state(std::span(state.x).first(policy_->nstates()));
  for (std::size_t l = 0; l <= m; ++l) {
    const bool city = l == m;
    const FilterStart start = city ? city_.filter_start : suburbs_[l].filter_start;
    const control::StateSpace& f = filter(l);
    if (start != FilterStart::reference || f.nstates() == 0 || (city && !city_.reference)) continue;
    // The steady state under a constant input r: x = (I - A)^-1 B r (filters are stable, so I - A is invertible).
    const double r = city ? *city_.reference : suburbs_[l].reference;
    const auto n = static_cast<Eigen::Index>(f.nstates());
    const Eigen::VectorXd x = (Eigen::MatrixXd::Identity(n, n) - f.A()).fullPivLu().solve(f.B() * r);
    std::copy(x.begin(), x.end(), state.x.begin() + static_cast<std::ptrdiff_t>(filter_offset_[l]));
  }
  return state;
}

void FeedbackLoop::step(std::size_t k, LoopState& state, Plant& plant, random::Rng& rng, const SignalLayout& layout,
                        std::span<double> row) const {
  assert(row.size() == layout.size() && layout.num_suburbs() == suburbs_.size());
  std::fill(row.begin(), row.end(), 0.0);
  const std::span<const double> x(state.x);
  const std::span<double> x_next(state.x_next);
  const std::size_t m = suburbs_.size();
  const std::span<double> error = layout.error(row);
  const ReferencesFrom& reference = in_force(k);
  for (std::size_t l = 0; l <= m; ++l) {
    const control::StateSpace& f = filter(l);
    state.filtered[l] = f.output(x.subspan(filter_offset_[l], f.nstates()), 0.0);
    if (l < m) error[l] = reference.reference[l] - state.filtered[l];
  }
  const std::size_t np = policy_->nstates();
  std::fill(state.offer.begin(), state.offer.end(), 0.0);
  policy_->act(k, policy::Inputs{reference.reference, std::span(state.filtered).first(m), error, reference.city,
                                 state.filtered[m]},
               x.first(np), x_next.first(np), state.offer);
  std::copy_n(state.offer.begin(), m, layout.incentive(row).begin());
  if (layout.priced_city()) layout.city_fee(row) = state.offer[m];
  assert(layout.priced_city() || state.offer[m] == 0.0);
  const PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
  plant.step(k, state.offer, rng, out);
  plant.measure(out, state.measured);
  const std::span<double> swing = layout.swing(row);
  if (!state.previous.empty())
    for (std::size_t j = 0; j < suburbs_.size(); ++j) swing[j] = std::abs(out.occupancy[j] - state.previous[j]);
  state.previous.assign(out.occupancy.begin(), out.occupancy.begin() + static_cast<std::ptrdiff_t>(m));
  for (std::size_t l = 0; l <= m; ++l) {
    const control::StateSpace& f = filter(l);
    f.next_state(x.subspan(filter_offset_[l], f.nstates()), state.measured[l], x_next.subspan(filter_offset_[l], f.nstates()));
  }
  std::swap(state.x, state.x_next);
}

void FeedbackLoop::simulate(std::uint64_t run, std::size_t steps, Plant& plant, random::Rng& rng,
                            const SignalLayout& layout,
                            const std::function<void(std::size_t, std::span<const double>)>& sink) const {
  plant.start_run(run, rng);
  LoopState state = initial_state();
  std::vector<double> row(layout.size());
  for (std::size_t k = 0; k < steps; ++k) {
    throw_if_stop_requested();
    step(k, state, plant, rng, layout, row);
    sink(k, row);
  }
}

}  // namespace ergopark::loop
