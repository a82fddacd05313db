#include "loop/ensemble.hpp"

#include "io/threads.hpp"
#include "loop/interrupt.hpp"
#include "loop/run_window.hpp"
#include "loop/worker_processes.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <utility>

namespace ergopark::loop {

void run_batch(const FeedbackLoop& loop, Plant& plant, const SignalLayout& layout, const EnsembleOptions& options,
               std::size_t b, StepStatistics& batch, const std::function<void(std::size_t)>& finished_steps) {
  if (!batch.ensure_shape(options.steps, layout.size())) batch.clear();
  std::size_t run = b * options.runs_per_batch;
  RunWindow window(loop, layout, options.window_from, options.steps);
  const auto sink = [&](std::size_t k, std::span<const double> row) {
    batch.add(k, row);
    window.add(k, row);
    if (options.on_row) options.on_row(run, k, row);
    if (options.progress_every_step) finished_steps(1);
    else if (k + 1 == options.steps) finished_steps(options.steps);
  };
  const std::size_t end = std::min(options.runs, (b + 1) * options.runs_per_batch);
  for (; run < end; ++run) {
    random::Rng rng = random::make_rng(options.seed, run);
    loop.simulate(run, options.steps, plant, rng, layout, sink);
    batch.add_run(run, window.finish());
  }
}

OrderedMerge::OrderedMerge(StepStatistics start, std::size_t first_batch, MergeListener on_merged)
    : total_(std::move(start)), has_total_(true), steps_(total_.steps()), signals_(total_.signals()),
      next_(first_batch), on_merged_(std::move(on_merged)) {}

OrderedMerge::OrderedMerge(std::size_t steps, std::size_t signals, MergeListener on_merged)
    : has_total_(false), steps_(steps), signals_(signals), next_(0), on_merged_(std::move(on_merged)) {}

OrderedMerge OrderedMerge::for_ensemble(const EnsembleOptions& options, std::size_t signals) {
  if (options.resume) return OrderedMerge(*options.resume, options.resume_batches, options.on_merged);
  return OrderedMerge(options.steps, signals, options.on_merged);
}

StepStatistics OrderedMerge::take() {
  if (!has_total_) return StepStatistics(steps_, signals_);
  has_total_ = false;
  return std::move(total_);
}

void OrderedMerge::merge_next(StepStatistics& stats) {
  if (has_total_) {
    total_.merge(stats);
  } else {
    total_ = std::exchange(stats, StepStatistics());
    has_total_ = true;
  }
}

void OrderedMerge::offer(std::size_t batch, StepStatistics& stats) {
  const std::size_t before = next_;
  if (batch == next_) {
    merge_next(stats);
    ++next_;
  } else {
    StepStatistics next_table;
    if (!spare_.empty()) {
      next_table = std::move(spare_.back());
      spare_.pop_back();
    }
    pending_.emplace(batch, std::exchange(stats, std::move(next_table)));
  }
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    merge_next(it->second);
    spare_.push_back(std::move(it->second));
    pending_.erase(it);
    ++next_;
  }
  if (next_ != before && on_merged_) on_merged_(next_, total_);
}

namespace {

void check(const EnsembleOptions& options, const SignalLayout& layout) {
  if (options.threads == 0) throw std::invalid_argument("ensemble: threads must be at least 1");
  if (options.runs_per_batch == 0) throw std::invalid_argument("ensemble: runs_per_batch must be at least 1");
  if (options.window_from >= options.steps) throw std::invalid_argument("ensemble: the window must start before the last step");
  if (options.resume && (options.resume->steps() != options.steps || options.resume->signals() != layout.size() ||
                         options.resume_batches > options.batches()))
    throw std::invalid_argument("ensemble: the resumed statistics do not fit this ensemble");
}

}  // namespace

EnsembleResult make_result(OrderedMerge& merge, const EnsembleOptions& options, std::exception_ptr error) {
  EnsembleResult result;
  result.batches_merged = merge.next();
  result.runs_merged = std::min(options.runs, merge.next() * options.runs_per_batch);
  result.complete = merge.next() == options.batches();
  result.stats = merge.take();
  if (error && is_interrupted(error)) result.interrupted = true;
  else if (error) result.error = error;
  return result;
}

namespace {

EnsembleResult run_on_threads(const FeedbackLoop& loop, const PlantFactory& make_plant, const SignalLayout& layout,
                              const EnsembleOptions& options, OrderedMerge& merge) {
  const std::size_t batches = options.batches();
  // A thread may run ahead of the merge by at most this many batches, which bounds memory.
  const std::size_t window = 2 * options.threads + 1;
  std::atomic<std::size_t> next_batch{options.resume_batches};
  std::atomic<std::size_t> steps_done{options.resume_batches * options.runs_per_batch * options.steps};
  // Progress is counted once per run unless asked per step: an atomic per abstract step would cost more
  // than the step.
  const auto finished_steps = [&](std::size_t n) {
    const std::size_t done = steps_done += n;
    if (options.on_progress) options.on_progress(done);
  };
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable merged_more;

  const auto worker = [&] {
    try {
      const std::unique_ptr<Plant> plant = make_plant();
      StepStatistics stats;  // made by run_batch, on this thread
      while (!failed) {
        const std::size_t b = next_batch++;
        if (b >= batches) break;
        {
          std::unique_lock lock(mutex);
          merged_more.wait(lock, [&] { return failed || b < merge.next() + window; });
          if (failed) break;
        }
        run_batch(loop, *plant, layout, options, b, stats, finished_steps);
        std::lock_guard lock(mutex);
        merge.offer(b, stats);
        merged_more.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
      merged_more.notify_all();
    }
  };

  // Several workers run on threads of their own, never on the calling thread: what they share (the loop,
  // its policy, the plant's description) was allocated by the calling thread, in its malloc arena, and a
  // worker there would allocate its run's state beside it, so its writes would keep taking those cache
  // lines from the other workers (false sharing: 2 threads were 1.0-1.6x over 1, by the heap's layout).
  // A thread's own arena keeps what it writes away from what they all read.
  io::run_on_threads(std::min(options.threads, batches - options.resume_batches), worker);
  return make_result(merge, options, error);
}

}  // namespace

EnsembleResult run_ensemble_until_stopped(const FeedbackLoop& loop, const PlantFactory& make_plant,
                                          const SignalLayout& layout, const EnsembleOptions& options) {
  check(options, layout);
  OrderedMerge merge = OrderedMerge::for_ensemble(options, layout.size());
  if (merge.next() == options.batches()) return make_result(merge, options, nullptr);
  if (options.workers > 0) {
    const std::exception_ptr error = run_in_worker_processes(loop, make_plant, layout, options, merge);
    return make_result(merge, options, error);
  }
  return run_on_threads(loop, make_plant, layout, options, merge);
}

StepStatistics run_ensemble(const FeedbackLoop& loop, const PlantFactory& make_plant, const SignalLayout& layout,
                            const EnsembleOptions& options) {
  EnsembleResult result = run_ensemble_until_stopped(loop, make_plant, layout, options);
  if (result.error) std::rethrow_exception(result.error);
  if (result.interrupted) throw Interrupted();
  return std::move(result.stats);
}

}  // namespace ergopark::loop
