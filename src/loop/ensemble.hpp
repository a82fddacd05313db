#pragma once
// Monte Carlo over runs (Drake's monte_carlo.h in spirit): run r draws every random number from
// make_rng(seed, r), so any run replays alone. Runs are grouped into fixed batches of kRunsPerBatch,
// each batch's statistics accumulated in run order and batches merged in batch order, so the result is
// bit-identical for any number of threads. Memory stays O(threads x steps x signals).
#include "loop/feedback_loop.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "loop/step_statistics.hpp"

#include <cstdint>
#include <functional>
#include <memory>

namespace ergopark::loop {

inline constexpr std::size_t kRunsPerBatch = 16;

using PlantFactory = std::function<std::unique_ptr<Plant>()>;

struct EnsembleOptions {
  std::size_t runs = 0;
  std::size_t steps = 0;
  std::uint64_t seed = 0;
  std::size_t threads = 1;  // >= 1; each thread builds its own plant
  // Called (from any thread) with the number of steps finished so far (of runs x steps): after every
  // run, or after every step when progress_every_step (slow plants such as SUMO, where a step is a day).
  std::function<void(std::size_t)> on_progress;
  bool progress_every_step = false;
};

// Runs the ensemble; rethrows the first exception a run raised, after stopping the others.
StepStatistics run_ensemble(const FeedbackLoop& loop, const PlantFactory& make_plant, const SignalLayout& layout,
                            const EnsembleOptions& options);

}  // namespace ergopark::loop
