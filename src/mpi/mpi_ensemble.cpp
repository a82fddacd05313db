#include "mpi/mpi_ensemble.hpp"

#include "loop/interrupt.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

namespace ergopark::mpi {

bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

Session::Session(int& argc, char**& argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void Session::wait_to_be_ended() const {
  MPI_Barrier(MPI_COMM_WORLD);  // rank 0 never comes: it ends every rank once it has written its results
  std::abort();
}

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

namespace {

// The first double of every batch message: what the sender has to say.
constexpr double kOk = 0.0, kInterrupted = 1.0, kFailed = 2.0;

int tag_of(std::size_t batch) { return static_cast<int>(batch % 32768); }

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

// Waits for `request` until `deadline`; false if it is still open then.
bool wait_until(MPI_Request& request, std::chrono::steady_clock::time_point deadline) {
  int done = 0;
  while (MPI_Test(&request, &done, MPI_STATUS_IGNORE), !done) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Rank 0's receives from one other rank: two slots, as that rank sends two ahead.
struct Inbox {
  static constexpr std::size_t kNone = 2;
  explicit Inbox(std::size_t message) : buffer{std::vector<double>(message), std::vector<double>(message)} {}
  // The posted slot with the lower batch: messages from one rank arrive in the order it sent them.
  std::size_t oldest() const {
    const bool a = request[0] != MPI_REQUEST_NULL, b = request[1] != MPI_REQUEST_NULL;
    if (a && b) return batch[0] < batch[1] ? 0 : 1;
    return a ? 0 : b ? 1 : kNone;
  }
  std::array<std::vector<double>, 2> buffer;
  std::array<MPI_Request, 2> request{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  std::array<std::size_t, 2> batch{0, 0};
  std::size_t next = 0;  // the batch of the next receive to post
  bool stopped = false;  // it sent a stop
};

void cancel(std::array<MPI_Request, 2>& requests) {
  for (MPI_Request& r : requests) {
    if (r == MPI_REQUEST_NULL) continue;
    MPI_Cancel(&r);
    MPI_Wait(&r, MPI_STATUS_IGNORE);
  }
}

}  // namespace

loop::EnsembleResult run_ensemble(Session& session, const loop::FeedbackLoop& loop,
                                  const loop::PlantFactory& make_plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options) {
  const auto ranks = static_cast<std::size_t>(session.size());
  const auto rank = static_cast<std::size_t>(session.rank());
  const std::size_t first = options.resume_batches, batches = options.batches();
  const std::size_t message = 1 + loop::StepStatistics::flat_size(options.steps, layout.size());
  const int count = static_cast<int>(message);
  const std::unique_ptr<loop::Plant> plant = make_plant();
  loop::StepStatistics stats(options.steps, layout.size());
  const std::size_t resumed_steps = first * options.runs_per_batch * options.steps;
  std::size_t steps_done = 0;
  const auto finished_steps = [&](std::size_t n) {
    steps_done += n;
    // Rank 0 sees its own share: the others', on equal shares, are as far.
    if (rank == 0 && options.on_progress) options.on_progress(resumed_steps + steps_done * ranks);
  };

  if (rank != 0) {
    // Two send buffers: the next batch runs while the last one's message is still on its way.
    std::array<std::vector<double>, 2> out{std::vector<double>(message), std::vector<double>(message)};
    std::array<MPI_Request, 2> sending{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
    std::exception_ptr why;
    for (std::size_t b = first + rank, n = 0; b < batches && !why; b += ranks, ++n) {
      std::vector<double>& buffer = out[n % 2];
      MPI_Wait(&sending[n % 2], MPI_STATUS_IGNORE);
      why = compute(loop, *plant, layout, options, b, stats, finished_steps);
      if (why) {
        write_stop(why, buffer);
      } else {
        buffer[0] = kOk;
        stats.write_flat(std::span(buffer).subspan(1));
      }
      MPI_Isend(buffer.data(), count, MPI_DOUBLE, 0, tag_of(b), MPI_COMM_WORLD, &sending[n % 2]);
    }
    MPI_Waitall(2, sending.data(), MPI_STATUSES_IGNORE);
    loop::EnsembleResult share;
    share.complete = !why;
    if (why && loop::is_interrupted(why)) share.interrupted = true;
    else if (why) share.error = why;
    return share;
  }

  // Rank 0 runs its own batches (first, first + P, ...) and between them takes what the other ranks have
  // sent, with two receives posted per rank (they send two ahead), so no rank waits on another's pace.
  // Everything merges in batch order; rank 0 runs ahead of the merge by at most `window` batches, which
  // bounds the tables held for it.
  const std::size_t window = 4 * ranks;
  loop::OrderedMerge merge(options.resume ? *options.resume : loop::StepStatistics(options.steps, layout.size()), first,
                           options.on_merged);
  std::vector<Inbox> inbox(ranks, Inbox(message));
  const auto post = [&](std::size_t q, std::size_t slot) {
    Inbox& box = inbox[q];
    if (box.next >= batches) return;
    box.batch[slot] = box.next;
    MPI_Irecv(box.buffer[slot].data(), count, MPI_DOUBLE, static_cast<int>(q), tag_of(box.next), MPI_COMM_WORLD,
              &box.request[slot]);
    box.next += ranks;
  };
  for (std::size_t q = 1; q < ranks; ++q) {
    inbox[q].next = first + q;
    post(q, 0);
    post(q, 1);
  }
  std::exception_ptr error;
  // A message that arrived: merged (and its receive posted again), or the stop it tells of.
  const auto take = [&](std::size_t q, std::size_t slot) {
    Inbox& box = inbox[q];
    box.stopped = box.buffer[slot][0] != kOk;
    if ((error = read_stop(box.buffer[slot], q))) return;
    stats.read_flat(std::span(box.buffer[slot]).subspan(1));
    merge.offer(box.batch[slot], stats);
    post(q, slot);
  };
  const auto take_arrived = [&] {
    for (std::size_t q = 1; q < ranks && !error; ++q)
      for (int done = 1; done && !error;) {
        const std::size_t slot = inbox[q].oldest();
        if (slot == Inbox::kNone) break;
        MPI_Test(&inbox[q].request[slot], &done, MPI_STATUS_IGNORE);
        if (done) take(q, slot);
      }
  };
  const auto wait_for_next = [&] {  // merge.next() is another rank's
    const std::size_t q = (merge.next() - first) % ranks, slot = inbox[q].oldest();
    assert(q != 0 && slot != Inbox::kNone && inbox[q].batch[slot] == merge.next());
    MPI_Wait(&inbox[q].request[slot], MPI_STATUS_IGNORE);
    take(q, slot);
  };
  for (std::size_t b = first; b < batches && !error; b += ranks) {
    while (!error && b >= merge.next() + window) wait_for_next();
    if (error) break;
    error = compute(loop, *plant, layout, options, b, stats, finished_steps);
    if (!error) merge.offer(b, stats);
    take_arrived();
  }
  while (!error && merge.next() < batches) wait_for_next();

  // A stop reaches every rank (mpirun and srun pass signals on): each sends one last message, its
  // batch in hand or that it stopped. Taking them lets every rank end by itself, with exit code 130.
  // Batches that arrive now lie beyond the merged prefix and are dropped; a resume runs them again.
  if (error && loop::is_interrupted(error)) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    for (std::size_t q = 1; q < ranks && !session.unfinished(); ++q) {
      for (std::size_t slot; !inbox[q].stopped && (slot = inbox[q].oldest()) != Inbox::kNone;) {
        if (!wait_until(inbox[q].request[slot], deadline)) {
          session.mark_unfinished();  // a rank did not stop: exit_code ends them all
          break;
        }
        inbox[q].stopped = inbox[q].buffer[slot][0] != kOk;
        if (!inbox[q].stopped) post(q, slot);
      }
    }
  }
  for (Inbox& box : inbox) cancel(box.request);  // nothing may land in buffers about to go
  return loop::make_result(merge, options, error);
}

}  // namespace ergopark::mpi
