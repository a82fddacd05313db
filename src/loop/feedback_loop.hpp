#pragma once
// The feedback loop of the paper's Fig. 2, one suburb authority per suburb j:
//   yhat_j[k] = F_j(y_j)[k]         (strictly proper filter: delay, moving average, ...; y_j is what the
//                                    plant measured of suburb j, its realised occupancy by default)
//   e_j[k]    = r_j - yhat_j[k]
//   pi_j[k]   = C_j(e_j)[k]         (lag controller, optionally limited)
//   y[k]      = plant(pi[k])        (drivers choose; y_j = realised occupancy of suburb j)
// A FeedbackLoop is an immutable description; a run's state (all controller and filter states) is a
// LoopState, cheap to copy and snapshot.
#include "control/controller.hpp"
#include "control/state_space.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "random/random.hpp"

#include <functional>
#include <vector>

namespace ergopark::loop {

// How a run's filter starts: empty (every state 0, the paper's), or as if it had measured the reference
// for ever (yhat[0] = dcgain * r: no error before the first measurement, so a loop with feedforward
// starts at rest at its operating point instead of reacting to an empty filter).
enum class FilterStart { zero, reference };

struct SuburbControl {
  double reference = 0.0;  // r_j, drivers wanted in suburb j
  control::Controller controller;
  control::StateSpace filter;
  FilterStart filter_start = FilterStart::zero;
};

struct LoopState {
  std::vector<double> x;         // controller states, then filter states
  std::vector<double> x_next;    // scratch for the update
  std::vector<double> measured;  // scratch: what the plant measured, per suburb
};

class FeedbackLoop {
 public:
  // Throws std::invalid_argument if a filter is not strictly proper (it would make y[k] depend on itself).
  explicit FeedbackLoop(std::vector<SuburbControl> suburbs);

  std::size_t num_suburbs() const { return suburbs_.size(); }
  const std::vector<SuburbControl>& suburbs() const { return suburbs_; }

  // Controllers at rest (state 0: no incentive history); filters empty or at the reference (FilterStart).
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
  std::vector<std::size_t> controller_offset_, filter_offset_;
  std::size_t total_states_ = 0;
};

}  // namespace ergopark::loop
