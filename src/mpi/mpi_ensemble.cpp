#include "mpi/mpi_ensemble.hpp"

#include "loop/interrupt.hpp"
#include "loop/worker_processes.hpp"

#include <mpi.h>

#include <array>
#include <cstdlib>
#include <functional>
#include <stdexcept>

namespace ergopark::mpi {
namespace {

// The first double of every batch message: what the sender has to say.
constexpr double kOk = 0.0, kInterrupted = 1.0, kFailed = 2.0;

}  // namespace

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

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();
}

namespace {

int tag_of(std::size_t batch) { return static_cast<int>(batch % 32768); }

// Runs batch b into stats; what happened, as a message status.
double compute(const loop::FeedbackLoop& loop, loop::Plant& plant, const loop::SignalLayout& layout,
               const loop::EnsembleOptions& options, std::size_t b, loop::StepStatistics& stats,
               const std::function<void(std::size_t)>& finished_steps) {
  try {
    loop::run_batch(loop, plant, layout, options, b, stats, finished_steps);
    return kOk;
  } catch (const loop::Interrupted&) {
    return kInterrupted;
  } catch (const std::exception&) {
    return kFailed;
  }
}

void cancel(std::vector<MPI_Request>& requests) {
  for (MPI_Request& r : requests) {
    if (r == MPI_REQUEST_NULL) continue;
    MPI_Cancel(&r);
    MPI_Wait(&r, MPI_STATUS_IGNORE);
  }
}

}  // namespace

loop::EnsembleResult run_ensemble(const Session& session, const loop::FeedbackLoop& loop,
                                  const loop::PlantFactory& make_plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options) {
  const auto ranks = static_cast<std::size_t>(session.size());
  const auto rank = static_cast<std::size_t>(session.rank());
  const std::size_t first = options.resume_batches, batches = options.batches();
  const std::size_t message = 1 + loop::StepStatistics::flat_size(options.steps, layout.size());
  const int count = static_cast<int>(message);
  const std::unique_ptr<loop::Plant> plant = make_plant();
  loop::StepStatistics stats(options.steps, layout.size());
  std::size_t steps_done = first * options.runs_per_batch * options.steps;
  const auto finished_steps = [&](std::size_t n) {
    steps_done += n;
    if (rank == 0 && options.on_progress) options.on_progress(steps_done * ranks);  // rank 0 sees its share
  };

  if (rank != 0) {
    // Two send buffers: the next batch runs while the last one's message is still on its way.
    std::array<std::vector<double>, 2> out{std::vector<double>(message), std::vector<double>(message)};
    std::array<MPI_Request, 2> sending{MPI_REQUEST_NULL, MPI_REQUEST_NULL};
    bool ok = true;
    for (std::size_t b = first + rank, n = 0; b < batches && ok; b += ranks, ++n) {
      std::vector<double>& buffer = out[n % 2];
      MPI_Wait(&sending[n % 2], MPI_STATUS_IGNORE);
      buffer[0] = compute(loop, *plant, layout, options, b, stats, finished_steps);
      ok = buffer[0] == kOk;
      if (ok) stats.write_flat(std::span(buffer).subspan(1));
      MPI_Isend(buffer.data(), count, MPI_DOUBLE, 0, tag_of(b), MPI_COMM_WORLD, &sending[n % 2]);
    }
    MPI_Waitall(2, sending.data(), MPI_STATUSES_IGNORE);
    loop::EnsembleResult share;
    share.complete = ok;
    return share;
  }

  // Rank 0: in rounds of one batch per rank, its own first; the other ranks' receives are posted before
  // it runs its own, so they can land meanwhile. Everything merges in batch order.
  loop::OrderedMerge merge(options.resume ? *options.resume : loop::StepStatistics(options.steps, layout.size()), first);
  std::vector<std::vector<double>> in(ranks - 1, std::vector<double>(message));
  std::vector<MPI_Request> receiving(ranks - 1, MPI_REQUEST_NULL);
  std::exception_ptr error;
  const auto take = [&](double status, std::size_t owner) {
    if (status == kInterrupted) error = std::make_exception_ptr(loop::Interrupted());
    if (status == kFailed) error = std::make_exception_ptr(std::runtime_error("a run failed on MPI rank " + std::to_string(owner)));
    return !error;
  };
  for (std::size_t round = first; round < batches && !error; round += ranks) {
    const std::size_t others = std::min(ranks, batches - round) - 1;
    for (std::size_t q = 1; q <= others; ++q)
      MPI_Irecv(in[q - 1].data(), count, MPI_DOUBLE, static_cast<int>(q), tag_of(round + q), MPI_COMM_WORLD,
                &receiving[q - 1]);
    if (take(compute(loop, *plant, layout, options, round, stats, finished_steps), 0)) merge.offer(round, stats);
    for (std::size_t q = 1; q <= others && !error; ++q) {
      MPI_Wait(&receiving[q - 1], MPI_STATUS_IGNORE);
      if (!take(in[q - 1][0], q)) break;
      stats.read_flat(std::span(in[q - 1]).subspan(1));
      merge.offer(round + q, stats);
    }
  }
  cancel(receiving);  // after a stop: nothing may land in buffers about to go
  return loop::make_result(merge, options, error);
}

}  // namespace ergopark::mpi
