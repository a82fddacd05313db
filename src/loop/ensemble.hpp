#pragma once
// Monte Carlo over runs (Drake's monte_carlo.h in spirit): run r draws every random number from
// make_rng(seed, r), so any run replays alone. Runs are grouped into batches of fixed composition
// (runs_per_batch, never the number of threads or processes); each batch's statistics accumulate in run
// order and batches merge in batch order, so the result is bit-identical however the batches are spread
// over threads, worker processes or MPI ranks, and a stopped ensemble resumes from its merged prefix.
#include "loop/feedback_loop.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "loop/step_statistics.hpp"

#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace ergopark::loop {

inline constexpr std::size_t kRunsPerBatch = 16;

using PlantFactory = std::function<std::unique_ptr<Plant>()>;
// Hears of the merged statistics of batches [0, merged) each time that prefix grows.
using MergeListener = std::function<void(std::size_t merged, const StepStatistics& stats)>;

// How big an ensemble is and where it runs: the one type that a command's settings and the ensemble's
// options share (app::RunSettings), so they are never copied field by field.
struct EnsembleShape {
  std::size_t runs = 0;
  std::size_t steps = 0;
  std::uint64_t seed = 0;
  std::size_t threads = 1;  // in-process threads, each with its own plant
  std::size_t workers = 0;  // > 0: forked worker processes instead of threads (for libsumo)
  // Each run's means are taken over steps [window_from, steps) (RunWindow): the rows comparisons use.
  std::size_t window_from = 0;
};

struct EnsembleOptions : EnsembleShape {
  std::size_t runs_per_batch = kRunsPerBatch;
  // Called (from any thread) with the number of steps finished so far (of runs x steps): after every
  // run, or after every step when progress_every_step (slow plants such as SUMO, where a step is a day).
  std::function<void(std::size_t)> on_progress;
  bool progress_every_step = false;
  // Called with every finished step's signals (in the process that ran it).
  std::function<void(std::size_t run, std::size_t step, std::span<const double> row)> on_row;
  // Called in the process that merges, one call at a time (a checkpoint written as batches finish
  // survives a SIGKILL of that process).
  MergeListener on_merged;
  // Resume: the merged statistics of batches [0, resume_batches) of an earlier, stopped ensemble.
  std::optional<StepStatistics> resume;
  std::size_t resume_batches = 0;

  std::size_t batches() const { return (runs + runs_per_batch - 1) / runs_per_batch; }
};

// What an ensemble got through: the statistics of batches [0, batches_merged), complete when that is
// every batch; otherwise it stopped on a request (interrupted) or on a failure (error).
struct EnsembleResult {
  StepStatistics stats;
  std::size_t batches_merged = 0;
  std::size_t runs_merged = 0;
  bool complete = false;
  bool interrupted = false;
  std::exception_ptr error;
};

// The runs of batch b, in order, with one plant, into batch (cleared first, or made if it is not a table
// of steps x signals: one table reused from batch to batch, made by its thread), each run's window means
// (RunWindow) as its row; finished_steps(n) hears of n more steps done (every step if
// options.progress_every_step, else every run).
void run_batch(const FeedbackLoop& loop, Plant& plant, const SignalLayout& layout, const EnsembleOptions& options,
               std::size_t b, StepStatistics& batch, const std::function<void(std::size_t)>& finished_steps);

// Merges batch results in batch order, holding early arrivals until their predecessors come.
class OrderedMerge {
 public:
  // Batches [first_batch, ...) merged into `start`, the table of those before (a resumed ensemble's).
  OrderedMerge(StepStatistics start, std::size_t first_batch, MergeListener on_merged = {});
  // Batches [0, ...) of steps x signals from nothing: the first batch's table becomes the total (Chan's
  // merge into an empty table is that table, bit for bit while squared means are finite), so no table is
  // made before a batch is in.
  OrderedMerge(std::size_t steps, std::size_t signals, MergeListener on_merged = {});
  // The merge an ensemble of `options` starts with: its resumed table, else nothing.
  static OrderedMerge for_ensemble(const EnsembleOptions& options, std::size_t signals);

  // Takes batch's table: merged at once when batch is the next one, else held until its predecessors
  // come. stats is left holding a table to fill next, its contents unspecified: its own when merged at
  // once, else one that an earlier held batch left, else an empty one (none spare, or its own became the
  // total) for the caller to size with StepStatistics::ensure_shape, outside the lock that guards the
  // merge: a fresh table is ~120 fresh pages, ~10 us each in the VMs here. Tables move, never copy, so an
  // ensemble touches its memory once.
  void offer(std::size_t batch, StepStatistics& stats);
  std::size_t next() const { return next_; }        // the first batch not yet merged
  std::size_t pending() const { return pending_.size(); }
  // The merged table (empty until the first batch is in, in a merge from nothing).
  const StepStatistics& total() const { return total_; }
  // The merged table; one of nothing (steps x signals) if no batch is in.
  StepStatistics take();

 private:
  void merge_next(StepStatistics& stats);

  StepStatistics total_;
  bool has_total_;
  std::size_t steps_, signals_;
  std::size_t next_;
  std::map<std::size_t, StepStatistics> pending_;
  std::vector<StepStatistics> spare_;  // tables of held batches since merged, to hand back
  MergeListener on_merged_;
};

// The result of a merge that stopped (or finished): error, if any, tells why it stopped.
EnsembleResult make_result(OrderedMerge& merge, const EnsembleOptions& options, std::exception_ptr error);

// Runs the ensemble on threads (or worker processes when options.workers > 0). Failures of runs do not
// throw: they stop the ensemble and come back in the result with what was merged before them.
EnsembleResult run_ensemble_until_stopped(const FeedbackLoop& loop, const PlantFactory& make_plant,
                                          const SignalLayout& layout, const EnsembleOptions& options);

// The same, all or nothing: rethrows a run's failure (or Interrupted).
StepStatistics run_ensemble(const FeedbackLoop& loop, const PlantFactory& make_plant, const SignalLayout& layout,
                            const EnsembleOptions& options);

}  // namespace ergopark::loop
