#pragma once
// Statistics across runs of every signal at every step, streamed: memory is steps x signals whatever
// the number of runs. Welford updates within a batch of runs, Chan et al.'s pairwise formula to merge
// batches. Floating-point merging is not associative, so callers that want results independent of
// parallelism merge batches of fixed composition in a fixed order (see Ensemble).
// Beside them, one short row per run: its means over the window (RunWindow), the independent
// observations that confidence intervals are taken from (a row per run, not per step: runs x columns).
#include <cstddef>
#include <span>
#include <vector>

namespace ergopark::loop {

class StepStatistics {
 public:
  StepStatistics() = default;
  StepStatistics(std::size_t steps, std::size_t signals);

  std::size_t steps() const { return steps_; }
  std::size_t signals() const { return signals_; }

  void add(std::size_t step, std::span<const double> row);
  void merge(const StepStatistics& other);
  void clear();
  // Makes this a cleared table of steps x signals if it has another shape (such as the empty table an
  // OrderedMerge hands back) and returns true; a table of that shape is left as it is (false).
  bool ensure_shape(std::size_t steps, std::size_t signals);

  std::size_t count(std::size_t step) const { return count_[step]; }
  double mean(std::size_t step, std::size_t signal) const { return mean_[at(step, signal)]; }
  // Sample standard deviation across runs (n - 1 in the denominator); 0 for a single run.
  double stddev(std::size_t step, std::size_t signal) const;
  double min(std::size_t step, std::size_t signal) const { return min_[at(step, signal)]; }
  double max(std::size_t step, std::size_t signal) const { return max_[at(step, signal)]; }

  // Run `run`'s row of means; rows come in run order (the next run after the last, or any run first).
  void add_run(std::size_t run, std::span<const double> means);
  std::size_t runs() const { return run_columns_ == 0 ? 0 : run_means_.size() / run_columns_; }
  std::size_t first_run() const { return first_run_; }
  std::size_t run_columns() const { return run_columns_; }
  // The row of run first_run() + i.
  std::span<const double> run_means(std::size_t i) const {
    return std::span(run_means_).subspan(i * run_columns_, run_columns_);
  }

  // Raw state, to compare tables bit for bit.
  struct Raw {
    std::vector<double> count, mean, m2, min, max, run_means;
  };
  Raw raw() const;

  // The state as one flat array of doubles (count, mean, m2, min, max, then first run, runs, run columns
  // and the rows), bit-exact, for moving statistics between processes and to checkpoints. read_flat
  // overwrites this table in place (no allocation once the rows fit: the MPI and worker paths reuse one
  // table per message) and reads exactly flat_size(steps, signals, its run columns, its runs) values.
  static std::size_t flat_size(std::size_t steps, std::size_t signals, std::size_t run_columns, std::size_t runs) {
    return steps + 4 * steps * signals + 3 + run_columns * runs;
  }
  std::size_t flat_size() const { return flat_size(steps_, signals_, run_columns_, runs()); }
  void write_flat(std::span<double> out) const;
  void read_flat(std::span<const double> in);

 private:
  std::size_t at(std::size_t step, std::size_t signal) const { return step * signals_ + signal; }

  std::size_t steps_ = 0, signals_ = 0;
  std::vector<std::size_t> count_;
  std::vector<double> mean_, m2_, min_, max_;
  std::size_t first_run_ = 0, run_columns_ = 0;
  std::vector<double> run_means_;  // runs x run_columns_
};

// The flat array of a table, and a table from one.
std::vector<double> serialise(const StepStatistics& stats);
StepStatistics deserialise(std::size_t steps, std::size_t signals, std::span<const double> data);

}  // namespace ergopark::loop
