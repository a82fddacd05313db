#pragma once
// `ergopark estimate DATA --model MODEL.yaml --out DIR`: the drivers' utilities estimated from survey
// data by maximum likelihood (src/estimate/): a multinomial logit, or a mixed logit with random
// coefficients. Writes DIR/estimates.md, DIR/estimates.json and DIR/shares.csv, and prints the table.
// With --scenario S.yaml --map ALTERNATIVE=LOCATION ... --cost EXPR, also a copy of S whose classes
// choose by the estimate (estimate/transfer.hpp), written the way `tune` rewrites a file.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ergopark::app {

struct EstimateArgs {
  std::string data, model, out;
  std::optional<std::size_t> threads;
  std::string segment;  // shares also by this column
  bool overwrite = false;
  // Into a scenario: its classes (all by default) given the estimated tastes, written to scenario_out
  // (default DIR/scenario.yaml).
  std::string scenario, scenario_out, cost, currency;
  std::vector<std::string> map, at, classes;
};

// Adds the `estimate` subcommand to app, parsing into args (which must outlive the parse).
CLI::App* add_estimate_command(CLI::App& app, EstimateArgs& args);

// Runs it. scenario::InputError (exit 2) for bad data, a bad model or a parameter that is not
// identified, and for a bad --scenario, --map, --cost, --at or --classes, before DIR is created.
int command_estimate(const EstimateArgs& args);

}  // namespace ergopark::app
