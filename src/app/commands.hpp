#pragma once
// The ergopark command line: parsing and the subcommands. main() only maps errors to exit codes:
// InputError (bad scenario or arguments) -> 2, any other failure -> 1.
namespace ergopark::app {

int run_cli(int argc, char** argv);

}  // namespace ergopark::app
