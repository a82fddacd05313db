#pragma once
// The process an experiment runs in: one process (threads, or worker processes for SUMO) or an MPI
// job, its stop signals and its log. Every command runs ensembles through run_anywhere, which picks the
// way; only rank 0 of an MPI job writes outputs.
#include "loop/ensemble.hpp"
#include "loop/feedback_loop.hpp"

#include <string>

namespace ergopark::app {

// Progress and log lines go to stderr (stdout stays for data such as `check`'s report).
void log_to_stderr();

// SIGINT and SIGTERM request a cooperative stop; a repeated signal changes nothing.
void install_stop_handlers();

// Under mpirun/srun (built with MPI): ensembles spread over the ranks and only rank 0 writes.
// Call once from main, before run_cli; the session lives until main returns.
void use_mpi_if_launched(int& argc, char**& argv);
bool on_mpi();           // more than one MPI rank
bool writes_outputs();  // false on MPI ranks other than 0
// main's exit code; under MPI a failure (1) ends every rank here instead, as does a stop (130) that
// left a rank running.
int exit_code(int code);
// What starts an error line: "" in one process, "MPI rank r: " on the other ranks.
std::string error_prefix();

// The ensemble over the MPI ranks when launched by MPI, else in this process (threads or workers).
loop::EnsembleResult run_anywhere(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                  const loop::SignalLayout& layout, const loop::EnsembleOptions& options);
// On a rank other than 0 after a failure: rank 0 reports it and ends the job; this waits for that.
void wait_for_rank0_to_end_the_job();

}  // namespace ergopark::app
