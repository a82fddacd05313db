#pragma once
// The feedback loop of the paper's Fig. 2, one suburb authority per suburb j:
//   yhat_j[k] = F_j(y_j)[k]         (strictly proper filter: delay, moving average, ...; y_j is what the
//                                    plant measured of suburb j, its realised occupancy by default)
//   e_j[k]    = r_j[k] - yhat_j[k]  (references may change at given steps: events)
//   yhat_C[k] = F_C(y_C)[k]         (the City's occupancy, filtered likewise, for policies that regulate it
//                                    against its reference r_C, when the scenario sets one)
//   pi[k], f[k] = P(r, yhat, e)[k]  (the policy: the suburbs' own LTI controllers C_j(e_j), or another rule;
//                                    f is the change of the City's parking fee, 0 unless the policy prices it)
//   y[k]      = plant(pi[k], f[k])  (drivers choose; y_j = realised occupancy of suburb j)
// A FeedbackLoop is an immutable description; a run's state (policy and filter states) is a LoopState,
// cheap to copy and snapshot.
#include "control/controller.hpp"
#include "control/state_space.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "policy/policy.hpp"
#include "random/random.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace ergopark::loop {

using control::FilterStart;

// One suburb as the scenario describes it: its reference, its own controller and its filter.
struct SuburbControl {
  double reference = 0.0;  // r_j, drivers wanted in suburb j
  control::Controller controller;
  control::StateSpace filter;
  FilterStart filter_start = FilterStart::zero;
};

// The City's reference where none is set: no policy may regulate the City then.
inline constexpr double kNoReference = std::numeric_limits<double>::quiet_NaN();

// How the loop measures the City: against its reference r_C (if the scenario sets one) through a
// strictly proper filter, by default a one-step delay that starts at the reference.
struct CityMeasurement {
  std::optional<double> reference;
  control::StateSpace filter = control::delay(1);
  FilterStart filter_start = FilterStart::reference;
};

// References in force from a step on (events): every suburb's r_j, and the City's r_C (kNoReference if
// it has none), from `step` until the next change.
struct ReferencesFrom {
  std::size_t step = 0;
  std::vector<double> reference;
  double city = kNoReference;
};

struct LoopState {
  std::vector<double> x;         // policy states, then filter states
  std::vector<double> x_next;    // scratch for the update
  std::vector<double> measured;  // scratch: what the plant measured, per location (City last)
  std::vector<double> filtered;  // scratch: yhat, per location (City last)
  std::vector<double> offer;     // scratch: the policy's incentives, then the City's fee change
  std::vector<double> previous;  // y_j[k-1], for the swing signal
};

class FeedbackLoop {
 public:
  // The suburbs' own controllers as the policy. Throws std::invalid_argument if a filter is not
  // strictly proper (it would make y[k] depend on itself).
  explicit FeedbackLoop(std::vector<SuburbControl> suburbs);
  // The suburbs' references, filters and filter starts with another policy, reference changes (sorted by
  // step, each with one reference per suburb and the City's) and how the City is measured. Throws
  // std::invalid_argument for a policy that regulates the City when it has no reference.
  FeedbackLoop(const std::vector<SuburbControl>& suburbs, std::shared_ptr<const policy::Policy> policy,
               std::vector<ReferencesFrom> reference_changes = {}, CityMeasurement city = {});

  std::size_t num_suburbs() const { return suburbs_.size(); }
  const std::vector<SuburbControl>& suburbs() const { return suburbs_; }
  const policy::Policy& policy() const { return *policy_; }
  // r[k]: the suburbs' references in force at step k, and the City's (kNoReference if none).
  const std::vector<double>& references_at(std::size_t k) const { return in_force(k).reference; }
  double city_reference_at(std::size_t k) const { return in_force(k).city; }

  // The policy's initial state; filters empty or at the reference (FilterStart).
  LoopState initial_state() const;

  // One step k: writes incentive, error (the City's fee change if the layout has it) and the plant's
  // outputs into `row` (laid out by `layout`) and advances the state.
  void step(std::size_t k, LoopState& state, Plant& plant, random::Rng& rng, const SignalLayout& layout,
            std::span<double> row) const;

  // A whole run of `steps` steps from the initial state; `sink(k, row)` receives every step's signals.
  void simulate(std::uint64_t run, std::size_t steps, Plant& plant, random::Rng& rng, const SignalLayout& layout,
                const std::function<void(std::size_t, std::span<const double>)>& sink) const;

 private:
  const control::StateSpace& filter(std::size_t location) const;  // suburbs', then the City's
  const ReferencesFrom& in_force(std::size_t k) const;

  std::vector<SuburbControl> suburbs_;
  std::shared_ptr<const policy::Policy> policy_;
  std::vector<ReferencesFrom> references_;  // from step 0 on, then the changes
  CityMeasurement city_;
  std::vector<std::size_t> filter_offset_;
  std::size_t total_states_ = 0;
};

}  // namespace ergopark::loop
