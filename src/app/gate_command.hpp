#pragma once
// `ergopark gate BASE NEW` on the command line; the gate itself is analysis/gate.hpp.
#include "analysis/gate.hpp"

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ergopark::app {

struct GateArgs {
  std::string base, next;
  std::vector<std::string> metrics;
  std::vector<std::string> tolerances;
  double confidence = analysis::kDefaultGateConfidence;
  std::string json;  // empty: none
};

// Adds the `gate` subcommand to app, parsing into args (which must outlive the parse).
CLI::App* add_gate_command(CLI::App& app, GateArgs& args);

// Runs it: prints the report, writes --json, returns 0, 1 or 3; throws scenario::InputError (exit 2) for
// unreadable results, results that cannot be compared (after writing --json with the problems) and a
// --json that cannot be written (exit 1, main's code for other failures, would read as "changed").
int command_gate(const GateArgs& args);

}  // namespace ergopark::app
