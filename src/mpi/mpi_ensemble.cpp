#include "mpi/mpi_ensemble.hpp"

#include "loop/interrupt.hpp"
#include "loop/run_window.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace ergopark::mpi {

namespace {

class MpiSession final : public Session {
 public:
  MpiSession(int& argc, char**& argv) {
    // Rank 0 talks to the other ranks from a thread of its own while its main thread runs batches.
    int provided = MPI_THREAD_SINGLE;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
    if (provided < MPI_THREAD_SERIALIZED) {
      MPI_Finalize();
      throw std::runtime_error("MPI: this MPI library cannot serve calls from a second thread (MPI_THREAD_SERIALIZED)");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiSession() override { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  [[noreturn]] void abort(int code) const override {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::abort();
  }

  [[noreturn]] void wait_to_be_ended() const override {
    MPI_Barrier(MPI_COMM_WORLD);  // rank 0 never comes: it ends every rank once it has written its results
    std::abort();
  }

  void mark_unfinished() { unfinished_ = true; }
  bool unfinished() const override { return unfinished_; }

  loop::EnsembleResult run_ensemble(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                    const loop::SignalLayout& layout, const loop::EnsembleOptions& options) override;

 private:
  int rank_ = 0, size_ = 1;
  bool unfinished_ = false;
};

// The first double of every batch message: what the sender has to say.
constexpr double kOk = 0.0, kInterrupted = 1.0, kFailed = 2.0;

// Runs batch b into stats: null, or why it stopped.
std::exception_ptr compute(const loop::FeedbackLoop& loop, loop::Plant& plant, const loop::SignalLayout& layout,
                           const loop::EnsembleOptions& options, std::size_t b, loop::StepStatistics& stats,
                           const std::function<void(std::size_t)>& finished_steps) {
  try {
    loop::run_batch(loop, plant, layout, options, b, stats, finished_steps);
    return nullptr;
  } catch (...) {
    return std::current_exception();
  }
}

// A stopped batch's message: its status, then for a failure the length and bytes of its message.
void write_stop(const std::exception_ptr& why, std::span<double> message) {
  std::string text;
  try {
    std::rethrow_exception(why);
  } catch (const loop::Interrupted&) {
    message[0] = kInterrupted;
    return;
  } catch (const std::exception& e) {
    text = e.what();
  } catch (...) {
    text = "unknown error";
  }
  message[0] = kFailed;
  const std::size_t bytes = std::min(text.size(), (std::max<std::size_t>(message.size(), 2) - 2) * sizeof(double));
  message[1] = static_cast<double>(bytes);
  std::memcpy(message.data() + 2, text.data(), bytes);
}

// What stopped a batch on another rank, from its message; null if it ran through.
std::exception_ptr read_stop(std::span<const double> message, std::size_t rank) {
  if (message[0] == kOk) return nullptr;
  if (message[0] == kInterrupted) return std::make_exception_ptr(loop::Interrupted());
  const std::string text(reinterpret_cast<const char*>(message.data() + 2), static_cast<std::size_t>(message[1]));
  return std::make_exception_ptr(std::runtime_error(text + " (MPI rank " + std::to_string(rank) + ")"));
}

// What a rank's message to rank 0 holds: the batch, then kOk and its statistics or a stop (write_stop).
constexpr int kResultTag = 1, kAssignmentTag = 2;
// rank 0's answers other than a batch: none is left for the asker, or the ensemble was stopped (the
// asker may have been waiting when the signal came, and must end as interrupted too)
constexpr double kNoBatch = -1.0, kStopped = -2.0;
// Batches another rank holds at once: the one it runs and the next, already on its way, so that it never
// waits for rank 0's answer between two batches.
constexpr std::size_t kHeld = 2;

std::size_t runs_in(const loop::EnsembleOptions& options, std::size_t b) {
  return std::min(options.runs, (b + 1) * options.runs_per_batch) - b * options.runs_per_batch;
}

// Another rank: runs what rank 0 assigns until it has had kHeld answers "no batch" (or one "stopped").
// Every result it sends earns one more answer; a stop earns none, and ends it.
loop::EnsembleResult run_assigned(const loop::FeedbackLoop& loop, loop::Plant& plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options, std::size_t message) {
  loop::StepStatistics stats;  // made by run_batch
  // Two send buffers: the next batch runs while the last one's message is still on its way.
  std::array<std::vector<double>, 2> out{std::vector<double>(message), std::vector<double>(message)};
  std::array<MPI_Request, 2> sending{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  std::exception_ptr why;
  for (std::size_t answers_due = kHeld, n = 0; answers_due > 0 && !why; --answers_due) {
    double assigned = kNoBatch;
    MPI_Recv(&assigned, 1, MPI_DOUBLE, 0, kAssignmentTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (assigned == kNoBatch) continue;
    if (assigned == kStopped) {
      why = std::make_exception_ptr(loop::Interrupted());
      break;
    }
    std::vector<double>& buffer = out[n % 2];
    MPI_Wait(&sending[n % 2], MPI_STATUS_IGNORE);
    buffer[0] = assigned;
    why = compute(loop, plant, layout, options, static_cast<std::size_t>(assigned), stats, [](std::size_t) {});
    if (why) {
      write_stop(why, std::span(buffer).subspan(1));
    } else {
      buffer[1] = kOk;
      stats.write_flat(std::span(buffer).subspan(2, stats.flat_size()));
      ++answers_due;
    }
    MPI_Isend(buffer.data(), static_cast<int>(message), MPI_DOUBLE, 0, kResultTag, MPI_COMM_WORLD, &sending[n++ % 2]);
  }
  MPI_Waitall(2, sending.data(), MPI_STATUSES_IGNORE);
  loop::EnsembleResult share;
  share.complete = !why;
  if (why && loop::is_interrupted(why)) share.interrupted = true;
  else if (why) share.error = why;
  return share;
}

// Rank 0: hands out batches in order to whoever asks first, its own loop (main thread) or another rank
// (answered by serve(), the communication thread, the only one that calls MPI meanwhile), and merges the
// results in batch order. No batch goes out more than `window` ahead of the merged prefix, which bounds
// the tables held for the merge.
class Dispatcher {
 public:
  Dispatcher(MpiSession& session, const loop::EnsembleOptions& options, const loop::SignalLayout& layout,
             std::size_t run_columns, std::size_t message)
      : session_(session), options_(options), ranks_(static_cast<std::size_t>(session.size())),
        batches_(options.batches()), window_(4 * ranks_), message_(message), next_(options.resume_batches),
        steps_done_(options.resume_batches * options.runs_per_batch * options.steps),
        signals_(layout.size()), run_columns_(run_columns), merge_(loop::OrderedMerge::for_ensemble(options, signals_)),
        answers_owed_(ranks_, kHeld), held_(ranks_, 0), stopped_(ranks_, false) {
    // Rank 0 takes the first batch, the others the next ones in rank order (a fixed start, so that a short
    // ensemble shares the same way every time).
    if (next_ < batches_) own_first_ = next_++;
  }

  // Rank 0's next batch: its first, then whichever is next; none when all are out or the ensemble stopped.
  std::optional<std::size_t> next_own() {
    std::unique_lock lock(mutex_);
    if (own_first_) return std::exchange(own_first_, std::nullopt);
    changed_.wait(lock, [&] { return error_ || next_ >= batches_ || next_ < merge_.next() + window_; });
    if (error_ || next_ >= batches_) return std::nullopt;
    return next_++;
  }

  void finished_steps(std::size_t n) { report(steps_done_ += n); }

  void own_result(std::size_t b, loop::StepStatistics& stats) {
    std::lock_guard lock(mutex_);
    merge_.offer(b, stats);
    changed_.notify_all();
  }

  void stop(std::exception_ptr why) {
    std::lock_guard lock(mutex_);
    stop_locked(std::move(why));
  }

  // The communication thread: answers the other ranks and takes their results until each has ended
  // (or at once on a failure: the process then ends every rank).
  void serve() {
    std::vector<double> buffer(message_);
    std::vector<std::pair<int, double>> answers;
    for (;;) {
      {
        std::lock_guard lock(mutex_);
        if (error_ && !loop::is_interrupted(error_)) return;
        if (error_ && std::chrono::steady_clock::now() > stop_deadline_) {
          session_.mark_unfinished();  // a rank did not stop: exit_code ends them all
          return;
        }
        bool all_ended = true;
        for (std::size_t q = 1; q < ranks_; ++q) {
          if (stopped_[q]) continue;
          for (; answers_owed_[q] > 0; --answers_owed_[q]) {
            const bool none = error_ || next_ >= batches_;
            if (!none && next_ >= merge_.next() + window_) break;  // answered once the merge catches up
            answers.emplace_back(static_cast<int>(q), error_ ? kStopped : none ? kNoBatch : static_cast<double>(next_));
            if (!none) ++next_, ++held_[q];
          }
          all_ended = all_ended && answers_owed_[q] == 0 && held_[q] == 0;
        }
        if (all_ended && answers.empty()) return;
      }
      for (const auto& [q, batch] : answers) MPI_Send(&batch, 1, MPI_DOUBLE, q, kAssignmentTag, MPI_COMM_WORLD);
      answers.clear();
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status);
      if (!arrived) {
        // Polling, not a blocking receive: Open MPI's spins and would take a core from the runs.
        std::this_thread::sleep_for(std::chrono::microseconds(100));
        continue;
      }
      MPI_Recv(buffer.data(), static_cast<int>(message_), MPI_DOUBLE, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      take(static_cast<std::size_t>(status.MPI_SOURCE), buffer);
    }
  }

  loop::EnsembleResult result() {
    std::lock_guard lock(mutex_);
    return loop::make_result(merge_, options_, error_);
  }

 private:
  void report(std::size_t done) const {
    if (options_.on_progress) options_.on_progress(done);
  }

  void stop_locked(std::exception_ptr why) {
    if (error_) return;
    error_ = std::move(why);
    // A stop reaches every rank (mpirun and srun pass signals on): each sends one last message, its batch
    // in hand or that it stopped, so that every rank ends by itself with exit code 130.
    stop_deadline_ = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    changed_.notify_all();
  }

  // A message from rank q: a batch's statistics (merged) or why q stopped. Batches that arrive after a
  // stop lie beyond the merged prefix and are dropped; a resume runs them again.
  void take(std::size_t q, std::span<const double> message) {
    const auto b = static_cast<std::size_t>(message[0]);
    std::lock_guard lock(mutex_);
    --held_[q];
    if (std::exception_ptr why = read_stop(message.subspan(1), q)) {
      stopped_[q] = true;
      stop_locked(std::move(why));
      return;
    }
    ++answers_owed_[q];
    if (error_) return;
    received_.ensure_shape(options_.steps, signals_);  // the merge may have kept the last one
    received_.read_flat(message.subspan(2, loop::StepStatistics::flat_size(options_.steps, signals_, run_columns_,
                                                                          runs_in(options_, b))));
    merge_.offer(b, received_);
    changed_.notify_all();
    report(steps_done_ += runs_in(options_, b) * options_.steps);
  }

  MpiSession& session_;
  const loop::EnsembleOptions& options_;
  const std::size_t ranks_, batches_, window_, message_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_;  // the first batch not handed out
  std::optional<std::size_t> own_first_;
  std::atomic<std::size_t> steps_done_;
  const std::size_t signals_, run_columns_;
  loop::OrderedMerge merge_;
  loop::StepStatistics received_;  // one table reused for every message
  std::vector<std::size_t> answers_owed_, held_;  // per rank: answers it waits for, batches it runs
  std::vector<bool> stopped_;
  std::exception_ptr error_;
  std::chrono::steady_clock::time_point stop_deadline_;
};

}  // namespace

loop::EnsembleResult MpiSession::run_ensemble(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                              const loop::SignalLayout& layout, const loop::EnsembleOptions& options) {
  // Every message has room for a whole batch's rows; the last batch's may be shorter.
  const std::size_t run_columns = loop::RunWindow::columns(loop, layout).size();
  const std::size_t message =
      2 + loop::StepStatistics::flat_size(options.steps, layout.size(), run_columns, options.runs_per_batch);
  const std::unique_ptr<loop::Plant> plant = make_plant();
  if (rank_ != 0) return run_assigned(loop, *plant, layout, options, message);

  Dispatcher dispatcher(*this, options, layout, run_columns, message);
  std::thread communication([&] { dispatcher.serve(); });
  loop::StepStatistics stats;  // made by run_batch
  while (const std::optional<std::size_t> b = dispatcher.next_own()) {
    if (std::exception_ptr why = compute(loop, *plant, layout, options, *b, stats,
                                         [&](std::size_t n) { dispatcher.finished_steps(n); })) {
      dispatcher.stop(std::move(why));
      break;
    }
    dispatcher.own_result(*b, stats);
  }
  communication.join();
  return dispatcher.result();
}

}  // namespace ergopark::mpi

ergopark::mpi::Session* ergopark_mpi_start_session(int* argc, char*** argv) {
  return new ergopark::mpi::MpiSession(*argc, *argv);
}
