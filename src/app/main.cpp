#include "app/commands.hpp"
#include "app/experiment.hpp"
#include "app/process.hpp"
#include "io/input_file.hpp"
#include "loop/interrupt.hpp"
#include "scenario/input_error.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  ergopark::app::log_to_stderr();
  int code = 0;
  try {
    // In the try: $ERGOPARK_MPI_PLUGIN naming no library is bad input, not std::terminate.
    ergopark::app::use_mpi_if_launched(argc, argv);
    ergopark::app::install_stop_handlers();  // after MPI's start: its handlers are not ours
    code = ergopark::app::run_cli(argc, argv);
  } catch (const ergopark::scenario::InputError& e) {
    // Every MPI rank reads the same input: rank 0 speaks for them.
    if (ergopark::app::writes_outputs())
      for (const auto& problem : e.problems()) std::fprintf(stderr, "error: %s\n", problem.to_string().c_str());
    code = 2;
  } catch (const ergopark::io::InputFileError& e) {
    // An input that is no regular file, or too large, read where no scenario key names it.
    if (ergopark::app::writes_outputs()) std::fprintf(stderr, "error: %s\n", e.what());
    code = 2;
  } catch (const ergopark::loop::Interrupted&) {
    code = 130;  // the shell's convention for a process stopped by SIGINT
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s%s\n", ergopark::app::error_prefix().c_str(), e.what());
    code = 1;
  }
  return ergopark::app::exit_code(code);
}
