#include "app/commands.hpp"
#include "app/experiment.hpp"
#include "loop/interrupt.hpp"
#include "scenario/input_error.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  ergopark::app::log_to_stderr();
  ergopark::app::use_mpi_if_launched(argc, argv);
  ergopark::app::install_stop_handlers();
  try {
    return ergopark::app::run_cli(argc, argv);
  } catch (const ergopark::scenario::InputError& e) {
    for (const auto& problem : e.problems()) std::fprintf(stderr, "error: %s\n", problem.to_string().c_str());
    return 2;
  } catch (const ergopark::loop::Interrupted&) {
    return 130;  // the shell's convention for a process stopped by SIGINT
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
