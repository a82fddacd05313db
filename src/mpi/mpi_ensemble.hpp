#pragma once
// Ensembles over MPI ranks (OpenMPI; `mpirun -n P ergopark ensemble ...`, or Slurm's `srun`): rank r
// runs the batches b with b % P == r and sends each batch's statistics to rank 0, which runs its own
// share too and merges them all in batch order, exactly as one process would, so stats.csv is
// byte-identical to a single-process run.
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

 private:
  int rank_ = 0, size_ = 1;
};

// The ensemble on all ranks; on rank 0 the merged result, on the others an empty one (complete
// tells whether this rank's share ran through).
loop::EnsembleResult run_ensemble(const Session& session, const loop::FeedbackLoop& loop,
                                  const loop::PlantFactory& make_plant, const loop::SignalLayout& layout,
                                  const loop::EnsembleOptions& options);

}  // namespace ergopark::mpi
