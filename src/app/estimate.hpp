#pragma once
// `ergopark estimate DATA --model MODEL.yaml --out DIR`: the drivers' utilities estimated from survey
// data by maximum likelihood (src/estimate/): a multinomial logit, or a mixed logit with random
// coefficients. Writes DIR/estimates.md, DIR/estimates.json and DIR/shares.csv, and prints the table.
#include <cstddef>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace ergopark::app {

struct EstimateArgs {
  std::string data, model, out;
  std::optional<std::size_t> threads;
  std::string segment;  // shares also by this column
  bool overwrite = false;
};

// Adds the `estimate` subcommand to app, parsing into args (which must outlive the parse).
CLI::App* add_estimate_command(CLI::App& app, EstimateArgs& args);

// Runs it. scenario::InputError (exit 2) for bad data, a bad model or a parameter that is not
// identified, before DIR is created.
int command_estimate(const EstimateArgs& args);

}  // namespace ergopark::app
