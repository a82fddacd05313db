#pragma once
// `ergopark diagnose SCENARIO --out DIR` on the command line: what it measures is analysis/diagnose.hpp.
// It writes DIR/diagnose.json (the settings, then the diagnosis) and prints a short summary and the
// verdict on stdout.
//
// Refused (InputError): SUMO scenarios (the ensembles need hundreds of thousands of plant steps, and a
// SUMO step is a simulated day) and scenarios with events (a loop that changes over time has no
// stationary distribution).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace ergopark::app {

// The paper's herding loop takes about 150-250 steps to forget its start, hence K = 1000 (the paper's own
// horizon); all of it takes a few seconds on two cores.
inline constexpr std::size_t kDefaultRuns = 500;
inline constexpr std::size_t kDefaultSteps = 1000;
inline constexpr std::size_t kDefaultLongSteps = 100000;

struct DiagnoseArgs {
  std::string scenario;
  std::string out;
  std::optional<std::size_t> runs, steps, long_steps, threads;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
};

// Adds the `diagnose` subcommand to app, parsing into args (which must outlive the parse).
CLI::App* add_diagnose_command(CLI::App& app, DiagnoseArgs& args);

// Runs it (defaults: R = kDefaultRuns, K = kDefaultSteps, L = kDefaultLongSteps, the scenario's seed,
// all cores). Throws
// scenario::InputError for bad arguments or a SUMO scenario, before DIR is created; loop::Interrupted
// on SIGINT/SIGTERM, writing nothing.
int command_diagnose(const DiagnoseArgs& args);

}  // namespace ergopark::app
