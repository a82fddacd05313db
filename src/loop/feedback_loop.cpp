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
                           std::vector<ReferencesFrom> reference_changes)
    : suburbs_(suburbs), policy_(std::move(policy)) {
  std::vector<double> initial;
  for (const auto& s : suburbs_) initial.push_back(s.reference);
  references_.push_back({0, std::move(initial)});
  for (auto& change : reference_changes) {
    if (change.reference.size() != suburbs_.size() || change.step <= references_.back().step)
      throw std::invalid_argument("feedback loop: reference changes need one reference per suburb, at increasing "
                                  "steps after 0");
    references_.push_back(std::move(change));
  }
  total_states_ = policy_->nstates();
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
    if (!suburbs_[j].filter.is_strictly_proper())
      throw std::invalid_argument("feedback loop: the filter of suburb " + std::to_string(j) +
                                  " has D != 0; filters must be strictly proper");
    filter_offset_.push_back(total_states_);
    total_states_ += suburbs_[j].filter.nstates();
  }
}

const std::vector<double>& FeedbackLoop::references_at(std::size_t k) const {
  const auto after = std::upper_bound(references_.begin(), references_.end(), k,
                                      [](std::size_t step, const ReferencesFrom& r) { return step < r.step; });
  return std::prev(after)->reference;
}

LoopState FeedbackLoop::initial_state() const {
  const std::size_t m = suburbs_.size();
  LoopState state{std::vector<double>(total_states_, 0.0), std::vector<double>(total_states_, 0.0),
                  std::vector<double>(m, 0.0), std::vector<double>(m, 0.0), {}};
  policy_->initial_state(std::span(state.x).first(policy_->nstates()));
  for (std::size_t j = 0; j < m; ++j) {
    const SuburbControl& s = suburbs_[j];
    if (s.filter_start != FilterStart::reference || s.filter.nstates() == 0) continue;
    // The steady state under a constant input r: x = (I - A)^-1 B r (filters are stable, so I - A is invertible).
    const auto n = static_cast<Eigen::Index>(s.filter.nstates());
    const Eigen::VectorXd x = (Eigen::MatrixXd::Identity(n, n) - s.filter.A()).fullPivLu().solve(s.filter.B() * s.reference);
    std::copy(x.begin(), x.end(), state.x.begin() + static_cast<std::ptrdiff_t>(filter_offset_[j]));
  }
  return state;
}

void FeedbackLoop::step(std::size_t k, LoopState& state, Plant& plant, random::Rng& rng, const SignalLayout& layout,
                        std::span<double> row) const {
  assert(row.size() == layout.size() && layout.num_suburbs() == suburbs_.size());
  std::fill(row.begin(), row.end(), 0.0);
  const std::span<const double> x(state.x);
  const std::span<double> x_next(state.x_next);
  const std::span<double> incentive = layout.incentive(row);
  const std::span<double> error = layout.error(row);
  const std::vector<double>& reference = references_at(k);
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
    const std::size_t nf = suburbs_[j].filter.nstates();
    state.filtered[j] = suburbs_[j].filter.output(x.subspan(filter_offset_[j], nf), 0.0);
    error[j] = reference[j] - state.filtered[j];
  }
  const std::size_t np = policy_->nstates();
  policy_->act(k, policy::Inputs{reference, state.filtered, error}, x.first(np), x_next.first(np), incentive);
  const PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
  plant.step(k, incentive, rng, out);
  plant.measure(out, state.measured);
  const std::span<double> swing = layout.swing(row);
  if (!state.previous.empty())
    for (std::size_t j = 0; j < suburbs_.size(); ++j) swing[j] = std::abs(out.occupancy[j] - state.previous[j]);
  state.previous.assign(out.occupancy.begin(), out.occupancy.begin() + static_cast<std::ptrdiff_t>(suburbs_.size()));
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
    const std::size_t nf = suburbs_[j].filter.nstates();
    suburbs_[j].filter.next_state(x.subspan(filter_offset_[j], nf), state.measured[j],
                                  x_next.subspan(filter_offset_[j], nf));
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
