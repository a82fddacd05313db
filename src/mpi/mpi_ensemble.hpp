#pragma once
// Ensembles over MPI ranks (OpenMPI; `mpirun -n P ergopark ensemble ...`, or Slurm's `srun`). Batches are
// handed out in order to whichever rank asks first: rank 0 runs batches on its main thread and answers the
// other ranks from a communication thread, each of which holds two batches at a time (the one it runs and
// the next) and sends back each one's statistics. Rank 0 merges them all in batch order, exactly as one
// process would, so stats.csv is byte-identical to a single-process run whatever the ranks' speeds.
#include "loop/ensemble.hpp"

namespace ergopark::mpi {

// True when a launcher (mpirun, srun) started this process; MPI is initialised only then, so a plain
// `ergopark` pays nothing for it.
bool launched_by_mpi();

// MPI_Init .. MPI_Finalize for the process's lifetime.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Ends every rank at once (after rank 0 wrote what finished).
  [[noreturn]] void abort(int code) const;
  // A rank other than 0 whose run failed: it told rank 0, and waits here for rank 0 to end it (so that
  // the failure's exit code, not this rank's, is the job's).
  [[noreturn]] void wait_to_be_ended() const;
  // Set when a stop left another rank running: the process must then end them all (abort).
  void mark_unfinished() { unfinished_ = true; }
  bool unfinished() const { return unfinished_; }

 private:
  int rank_ = 0, size_ = 1;
  bool unfinished_ = false;
};

// The ensemble on all ranks; on rank 0 the merged result, on the others an empty one that tells
// whether this rank's share ran through, was interrupted or failed (the failure also went to rank 0).
loop::EnsembleResult run_ensemble(Session& session, const loop::FeedbackLoop& loop,
                                  const loop::PlantFactory& make_plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options);

}  // namespace ergopark::mpi
