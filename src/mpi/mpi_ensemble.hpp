#pragma once
// Ensembles over MPI ranks (OpenMPI; `mpirun -n P ergopark ensemble ...`, or Slurm's `srun`). Batches are
// handed out in order to whichever rank asks first: rank 0 runs batches on its main thread and answers the
// other ranks from a communication thread, each of which holds two batches at a time (the one it runs and
// the next) and sends back each one's statistics. Rank 0 merges them all in batch order, exactly as one
// process would, so stats.csv is byte-identical to a single-process run whatever the ranks' speeds.
#include "loop/ensemble.hpp"

#include <cstdlib>

// The MPI code is a module of its own (libergopark_mpi.so, io/module.hpp), loaded only when a launcher
// started the process: a plain `ergopark` never maps OpenMPI.
namespace ergopark::mpi {

// True when a launcher (mpirun, srun) started this process; MPI is initialised only then, so a plain
// `ergopark` pays nothing for it.
inline bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

// MPI_Init .. MPI_Finalize for the session's lifetime, and the ensembles run in it.
class Session {
 public:
  virtual ~Session() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Ends every rank at once (after rank 0 wrote what finished).
  [[noreturn]] virtual void abort(int code) const = 0;
  // A rank other than 0 whose run failed: it told rank 0, and waits here for rank 0 to end it (so that
  // the failure's exit code, not this rank's, is the job's).
  [[noreturn]] virtual void wait_to_be_ended() const = 0;
  // Set when a stop left another rank running: the process must then end them all (abort).
  virtual bool unfinished() const = 0;
  // The ensemble on all ranks; on rank 0 the merged result, on the others an empty one that tells
  // whether this rank's share ran through, was interrupted or failed (the failure also went to rank 0).
  virtual loop::EnsembleResult run_ensemble(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                            const loop::SignalLayout& layout, const loop::EnsembleOptions& options) = 0;
};

}  // namespace ergopark::mpi

// The module's entry point: a new session (MPI_Init_thread with argc, argv). Throws std::runtime_error
// if this MPI cannot serve a second thread.
extern "C" ergopark::mpi::Session* ergopark_mpi_start_session(int* argc, char*** argv);
