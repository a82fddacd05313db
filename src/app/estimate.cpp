#include "app/estimate.hpp"

#include "app/arguments.hpp"
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/model.hpp"
#include "estimate/report.hpp"
#include "io/atomic_write.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <filesystem>

namespace ergopark::app {

CLI::App* add_estimate_command(CLI::App& app, EstimateArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "estimate", "Estimate drivers' utilities from survey data (one row per choice, Biogeme's wide layout) by "
                  "maximum likelihood: multinomial logit, or mixed logit with random coefficients; write "
                  "estimates.md, estimates.json and shares.csv");
  sub->add_option("data", args.data, "The data: CSV, or tab/space separated with a header row (swissmetro.dat)")->required();
  sub->add_option("--model", args.model, "The model file (YAML: alternatives, utilities, parameters; README.md)")->required();
  sub->add_option("--out", args.out, "Output directory (created; refused if not empty, unless --overwrite)")->required();
  sub->add_flag("--overwrite", args.overwrite, "Replace a non-empty --out wholly");
  sub->add_option("--threads", args.threads, "Threads for the mixed logit (default: all cores); results do not depend on it")
      ->check(count_check(kThreads));
  sub->add_option("--segment", args.segment, "Also give the observed and predicted shares by this column's values");
  return sub;
}

int command_estimate(const EstimateArgs& args) {
  const estimate::ModelSpec model = estimate::read_model(args.model);
  const estimate::DataTable table = estimate::read_table(args.data);
  const estimate::Design design = estimate::make_design(model, table, args.segment);
  const estimate::Results results =
      estimate::estimate(model, design, {args.threads.value_or(default_threads()), args.segment});
  claim_output_directory(args.out, args.overwrite, args.model);
  const std::filesystem::path out(args.out);
  std::filesystem::create_directories(out);
  const estimate::ReportSources sources{args.data, args.model};
  const std::string md = estimate::markdown_report(results, sources);
  io::write_atomically(out / "estimates.md", md);
  io::write_atomically(out / "estimates.json", estimate::json_report(results, sources));
  io::write_atomically(out / "shares.csv", estimate::shares_csv(results));
  fmt::print("{}", md);
  if (!results.fit.optimiser.converged) spdlog::warn("{}: the estimation did not converge: {}", args.model, results.fit.optimiser.message);
  spdlog::info("estimates in {} (estimates.md, estimates.json, shares.csv; plot: /usr/bin/python3 tools/plot_estimates.py {})",
               out.string(), out.string());
  return 0;
}

}  // namespace ergopark::app
