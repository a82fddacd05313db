#include "mpi/mpi_ensemble.hpp"

#include "loop/interrupt.hpp"
#include "loop/worker_processes.hpp"

#include <mpi.h>

#include <cstdlib>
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

loop::EnsembleResult run_ensemble(const Session& session, const loop::FeedbackLoop& loop,
                                  const loop::PlantFactory& make_plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options) {
  const auto ranks = static_cast<std::size_t>(session.size());
  const auto rank = static_cast<std::size_t>(session.rank());
  const std::size_t first = options.resume_batches;
  const std::size_t message = 1 + options.steps + 4 * options.steps * layout.size();
  const std::unique_ptr<loop::Plant> plant = make_plant();
  loop::OrderedMerge merge(options.resume ? *options.resume : loop::StepStatistics(options.steps, layout.size()), first);
  std::size_t steps_done = first * options.runs_per_batch * options.steps;
  const auto finished_steps = [&](std::size_t n) {
    steps_done += n;
    if (rank == 0 && options.on_progress) options.on_progress(steps_done * ranks);  // rank 0 sees its share
  };
  // Runs batch b here: its message (status, then the statistics).
  const auto compute = [&](std::size_t b) {
    std::vector<double> data{kOk};
    try {
      const std::vector<double> stats = loop::serialise(loop::run_batch(loop, *plant, layout, options, b, finished_steps));
      data.insert(data.end(), stats.begin(), stats.end());
    } catch (const loop::Interrupted&) {
      data = {kInterrupted};
    } catch (const std::exception&) {
      data = {kFailed};
    }
    data.resize(message, 0.0);
    return data;
  };

  std::exception_ptr error;
  for (std::size_t b = first; b < options.batches(); ++b) {
    const std::size_t owner = (b - first) % ranks;
    if (owner != rank && rank != 0) continue;
    std::vector<double> data;
    if (owner == rank) data = compute(b);
    if (rank != 0) {
      MPI_Send(data.data(), static_cast<int>(message), MPI_DOUBLE, 0, static_cast<int>(b % 32768), MPI_COMM_WORLD);
      if (data[0] != kOk) {
        error = std::make_exception_ptr(std::runtime_error("stopped"));
        break;
      }
      continue;
    }
    if (owner != 0) {
      data.resize(message);
      MPI_Recv(data.data(), static_cast<int>(message), MPI_DOUBLE, static_cast<int>(owner), static_cast<int>(b % 32768),
               MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    if (data[0] == kInterrupted) error = std::make_exception_ptr(loop::Interrupted());
    if (data[0] == kFailed) error = std::make_exception_ptr(std::runtime_error("a run failed on MPI rank " + std::to_string(owner)));
    if (error) break;
    merge.offer(b, loop::deserialise(options.steps, layout.size(), std::span(data).subspan(1)));
  }
  if (rank != 0) {
    loop::EnsembleResult share;
    share.complete = !error;
    return share;
  }
  return loop::make_result(merge, options, error);
}

}  // namespace ergopark::mpi
