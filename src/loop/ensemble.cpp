#include "loop/ensemble.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace ergopark::loop {

StepStatistics run_ensemble(const FeedbackLoop& loop, const PlantFactory& make_plant, const SignalLayout& layout,
                            const EnsembleOptions& options) {
  if (options.threads == 0) throw std::invalid_argument("ensemble: threads must be at least 1");
  const std::size_t batches = (options.runs + kRunsPerBatch - 1) / kRunsPerBatch;
  // A thread may run ahead of the merge by at most this many batches, which bounds memory.
  const std::size_t window = 2 * options.threads + 1;

  StepStatistics total(options.steps, layout.size());
  std::map<std::size_t, StepStatistics> finished;  // batches waiting for their predecessors
  std::size_t merged = 0;
  std::atomic<std::size_t> next_batch{0}, steps_done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable merged_more;

  const auto worker = [&] {
    try {
      const std::unique_ptr<Plant> plant = make_plant();
      StepStatistics batch(options.steps, layout.size());
      // Progress is counted once per run (an atomic per step would cost more than the abstract step).
      const auto sink = [&](std::size_t k, std::span<const double> row) {
        batch.add(k, row);
        if (!options.on_progress) return;
        if (options.progress_every_step) options.on_progress(++steps_done);
        else if (k + 1 == options.steps) options.on_progress(steps_done += options.steps);
      };
      while (!failed) {
        const std::size_t b = next_batch++;
        if (b >= batches) break;
        {
          std::unique_lock lock(mutex);
          merged_more.wait(lock, [&] { return failed || b < merged + window; });
        }
        batch.clear();
        const std::size_t end = std::min(options.runs, (b + 1) * kRunsPerBatch);
        for (std::size_t run = b * kRunsPerBatch; run < end && !failed; ++run) {
          random::Rng rng = random::make_rng(options.seed, run);
          loop.simulate(run, options.steps, *plant, rng, layout, sink);
        }
        std::lock_guard lock(mutex);
        finished.emplace(b, batch);
        for (auto it = finished.find(merged); it != finished.end(); it = finished.find(merged)) {
          total.merge(it->second);
          finished.erase(it);
          ++merged;
        }
        merged_more.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      failed = true;
      merged_more.notify_all();
    }
  };

  std::vector<std::thread> threads;
  const std::size_t n_threads = std::max<std::size_t>(1, std::min(options.threads, batches));
  for (std::size_t t = 0; t < n_threads; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return total;
}

}  // namespace ergopark::loop
