#pragma once
// `ergopark network ...`: build a network folder (networks/README.md, "Network folder format") from an
// existing SUMO scenario or an OpenStreetMap extract. The work is tools/make_network.py (sumolib,
// netconvert, duarouter); this command runs it with the Python interpreter CMake found with sumolib and
// passes every argument through, so `ergopark network --help` is the tool's own help. Its exit code is
// ergopark's: 0 built, 1 a SUMO tool failed, 2 bad input (one line naming the option, file or ID). With
// --scenario-out the tool also writes a starting scenario, whose controllers `tune` then designs.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ergopark::app {

CLI::App* add_network_command(CLI::App& app);

// `args`: the subcommand's remaining(). Runs the tool and returns its exit code; with --scenario-out, then
// `ergopark tune` on the starting scenario it wrote, in place. Throws std::runtime_error when the tool
// cannot be started.
int command_network(const std::vector<std::string>& args);

}  // namespace ergopark::app
