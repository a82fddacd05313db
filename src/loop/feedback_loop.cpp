#include "loop/feedback_loop.hpp"

#include "loop/interrupt.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace ergopark::loop {

FeedbackLoop::FeedbackLoop(std::vector<SuburbControl> suburbs) : suburbs_(std::move(suburbs)) {
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
    if (!suburbs_[j].filter.is_strictly_proper())
      throw std::invalid_argument("feedback loop: the filter of suburb " + std::to_string(j) +
                                  " has D != 0; filters must be strictly proper");
    controller_offset_.push_back(total_states_);
    total_states_ += suburbs_[j].controller.nstates();
    filter_offset_.push_back(total_states_);
    total_states_ += suburbs_[j].filter.nstates();
  }
}

LoopState FeedbackLoop::initial_state() const {
  LoopState state{std::vector<double>(total_states_, 0.0), std::vector<double>(total_states_, 0.0),
                  std::vector<double>(suburbs_.size(), 0.0)};
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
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
  for (std::size_t j = 0; j < suburbs_.size(); ++j) {
    const SuburbControl& s = suburbs_[j];
    const std::size_t nc = s.controller.nstates();
    const std::size_t nf = s.filter.nstates();
    const double yhat = s.filter.output(x.subspan(filter_offset_[j], nf), 0.0);
    error[j] = s.reference - yhat;
    incentive[j] = s.controller.step(x.subspan(controller_offset_[j], nc), error[j],
                                     x_next.subspan(controller_offset_[j], nc));
  }
  const PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
  plant.step(k, incentive, rng, out);
  plant.measure(out, state.measured);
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
