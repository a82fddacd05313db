#include "app/process.hpp"

#include "loop/interrupt.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <memory>

#ifdef ERGOPARK_WITH_MPI
#include "io/module.hpp"
#include "mpi/mpi_ensemble.hpp"
#endif

namespace ergopark::app {
namespace {

#ifdef ERGOPARK_WITH_MPI
std::unique_ptr<mpi::Session> mpi_session;
#endif

// A repeated signal only repeats the request: restoring the default action would let a second Ctrl-C
// end the process while it writes what finished (SIGKILL still ends it, and the checkpoint written as
// batches merge keeps their results).
void on_signal(int) { loop::request_stop(); }

}  // namespace

bool on_mpi() {
#ifdef ERGOPARK_WITH_MPI
  return mpi_session && mpi_session->size() > 1;
#else
  return false;
#endif
}

loop::EnsembleResult run_anywhere(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                  const loop::SignalLayout& layout, const loop::EnsembleOptions& options) {
#ifdef ERGOPARK_WITH_MPI
  if (on_mpi()) {
    loop::EnsembleOptions one = options;
    one.workers = 0;  // a rank is already a process of its own
    one.threads = 1;
    return mpi_session->run_ensemble(loop, make_plant, layout, one);
  }
#endif
  return loop::run_ensemble_until_stopped(loop, make_plant, layout, options);
}

void wait_for_rank0_to_end_the_job() {
#ifdef ERGOPARK_WITH_MPI
  if (mpi_session) mpi_session->wait_to_be_ended();
#endif
}

void use_mpi_if_launched([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef ERGOPARK_WITH_MPI
  if (!mpi::launched_by_mpi()) return;
  using Start = mpi::Session* (*)(int*, char***);
  static const auto start = reinterpret_cast<Start>(
      io::module_symbol("MPI ensembles", "ERGOPARK_MPI_PLUGIN", ERGOPARK_MPI_LIBRARY, "ergopark_mpi_start_session"));
  mpi_session.reset(start(&argc, &argv));
  if (mpi_session->rank() != 0) spdlog::set_level(spdlog::level::off);
#endif
}

int exit_code(int code) {
#ifdef ERGOPARK_WITH_MPI
  // Other ranks may be waiting on this one: a failure ends them all, and so does a stop that left one
  // running. Bad input (2) is the same on every rank, and each returns by itself.
  if (on_mpi() && (code == 1 || (code == 130 && mpi_session->unfinished()))) mpi_session->abort(code);
#endif
  return code;
}

std::string error_prefix() {
#ifdef ERGOPARK_WITH_MPI
  if (on_mpi() && mpi_session->rank() != 0) return fmt::format("MPI rank {}: ", mpi_session->rank());
#endif
  return "";
}

bool writes_outputs() {
#ifdef ERGOPARK_WITH_MPI
  return !mpi_session || mpi_session->rank() == 0;
#else
  return true;
#endif
}

void log_to_stderr() {
  spdlog::set_default_logger(spdlog::stderr_color_mt("ergopark"));
  spdlog::set_pattern("[%H:%M:%S] [%^%l%$] %v");
}

void install_stop_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace ergopark::app
