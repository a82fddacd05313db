#pragma once
// The feedback loop of the paper's Fig. 2, one suburb authority per suburb j:
//   yhat_j[k] = F_j(y_j)[k]         (strictly proper filter: delay, moving average, ...; y_j is what the
//                                    plant measured of suburb j, its realised occupancy by default)
//   e_j[k]    = r_j[k] - yhat_j[k]  (references may change at given steps: events)
//   pi[k]     = P(r, yhat, e)[k]    (the policy: the suburbs' own LTI controllers C_j(e_j), or another rule)
//   y[k]      = plant(pi[k])        (drivers choose; y_j = realised occupancy of suburb j)
// A FeedbackLoop is an immutable description; a run's state (policy and filter states) is a LoopState,
// cheap to copy and snapshot.
#include "control/controller.hpp"
#include "control/state_space.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "policy/policy.hpp"
#include "random/random.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace ergopark::loop {

// How a run's filter starts: empty (every state 0, the paper's), or as if it had measured the reference
// for ever (yhat[0] = dcgain * r: no error before the first measurement, so a loop with feedforward
// starts at rest at its operating point instead of reacting to an empty filter).
enum class FilterStart { zero, reference };

// One suburb as the scenario describes it: its reference, its own controller and its filter.
struct SuburbControl {
  double reference = 0.0;  // r_j, drivers wanted in suburb j
  control::Controller controller;
  control::StateSpace filter;
  FilterStart filter_start = FilterStart::zero;
};

// References in force from a step on (events): every suburb's r_j from `step` until the next change.
struct ReferencesFrom {
  std::size_t step = 0;
  std::vector<double> reference;
};

struct LoopState {
  std::vector<double> x;         // policy states, then filter states
  std::vector<double> x_next;    // scratch for the update
  std::vector<double> measured;  // scratch: what the plant measured, per suburb
  std::vector<double> filtered;  // scratch: yhat, per suburb
  std::vector<double> previous;  // y_j[k-1], for the swing signal
};

class FeedbackLoop {
 public:
  // The suburbs' own controllers as the policy. Throws std::invalid_argument if a filter is not
  // strictly proper (it would make y[k] depend on itself).
  explicit FeedbackLoop(std::vector<SuburbControl> suburbs);
  // The suburbs' references, filters and filter starts with another policy, and reference changes
  // (sorted by step, each with one reference per suburb).
  FeedbackLoop(const std::vector<SuburbControl>& suburbs, std::shared_ptr<const policy::Policy> policy,
               std::vector<ReferencesFrom> reference_changes = {});

  std::size_t num_suburbs() const { return suburbs_.size(); }
  const std::vector<SuburbControl>& suburbs() const { return suburbs_; }
  const policy::Policy& policy() const { return *policy_; }
  // r[k]: the references in force at step k.
  const std::vector<double>& references_at(std::size_t k) const;

  // The policy's initial state; filters empty or at the reference (FilterStart).
  LoopState initial_state() const;

  // One step k: writes incentive, error and the plant's outputs into `row` (laid out by `layout`) and
  // advances the state.
  void step(std::size_t k, LoopState& state, Plant& plant, random::Rng& rng, const SignalLayout& layout,
            std::span<double> row) const;

  // A whole run of `steps` steps from the initial state; `sink(k, row)` receives every step's signals.
  void simulate(std::uint64_t run, std::size_t steps, Plant& plant, random::Rng& rng, const SignalLayout& layout,
                const std::function<void(std::size_t, std::span<const double>)>& sink) const;

 private:
  std::vector<SuburbControl> suburbs_;
  std::shared_ptr<const policy::Policy> policy_;
  std::vector<ReferencesFrom> references_;  // from step 0 on, then the changes
  std::vector<std::size_t> filter_offset_;
  std::size_t total_states_ = 0;
};

}  // namespace ergopark::loop
