#include "app/estimate.hpp"

#include "app/arguments.hpp"
#include "app/inputs.hpp"
#include "app/output_paths.hpp"
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/model.hpp"
#include "estimate/report.hpp"
#include "estimate/transfer.hpp"
#include "io/atomic_write.hpp"
#include "scenario/rewrite.hpp"
#include "scenario/scenario.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <fmt/ranges.h>

namespace ergopark::app {

CLI::App* add_estimate_command(CLI::App& app, EstimateArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "estimate", "Estimate drivers' utilities from survey data (one row per choice, Biogeme's wide layout) by "
                  "maximum likelihood: multinomial logit, or mixed logit with random coefficients; write "
                  "estimates.md, estimates.json and shares.csv");
  sub->add_option("data", args.data, "The data: CSV, or tab/space separated with a header row (swissmetro.dat)")->required();
  sub->add_option("--model", args.model, "The model file (YAML: alternatives, utilities, parameters; docs/estimation.md)")->required();
  sub->add_option("--out", args.out, "Output directory (created; refused if not empty, unless --overwrite)")->required();
  sub->add_flag("--overwrite", args.overwrite, "Replace a non-empty --out wholly");
  sub->add_option("--threads", args.threads, "Threads for the mixed logit (default: all cores); results do not depend on it")
      ->check(count_check(kThreads));
  sub->add_option("--segment", args.segment, "Also give the observed and predicted shares by this column's values");
  const char* group = "Into a scenario";
  sub->add_option("--scenario", args.scenario,
                  "Also write a copy of this scenario whose classes choose by the estimate: each location takes the "
                  "utility of the alternative --map gives it (docs/estimation.md, 'Into a scenario')")
      ->group(group);
  sub->add_option("--map", args.map, "ALTERNATIVE=LOCATION, one for every location of the scenario (train=suburb1 car=city)")
      ->group(group);
  sub->add_option("--cost", args.cost,
                  "The utility of one unit of money paid, an expression of the parameters (B_COST / 100 when costs are "
                  "in hundreds): the incentive weight is its negative, and incentives are in that money")
      ->group(group);
  sub->add_option("--currency", args.currency, "The money unit of --cost (CHF), written as the scenario's currency")->group(group);
  sub->add_option("--at", args.at,
                  "COLUMN=VALUE: set this column on every row before averaging the regressors (GA=0: without a travel "
                  "pass)")
      ->group(group);
  sub->add_option("--classes", args.classes, "The classes to give the estimate (default: all)")->delimiter(',')->group(group);
  sub->add_option("--scenario-out", args.scenario_out, "Where the scenario goes (default: DIR/scenario.yaml)")->group(group);
  return sub;
}

namespace {

// NAME=VALUE of option `option`, or exit 2.
std::pair<std::string, std::string> split_pair(const std::string& option, const std::string& word, const char* form) {
  const std::size_t eq = word.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == word.size())
    bad_argument(option, fmt::format("'{}': expected {}", word, form));
  return {word.substr(0, eq), word.substr(eq + 1)};
}

// What --scenario asks for, read and checked before the estimation runs.
struct IntoScenario {
  scenario::Scenario scenario;
  estimate::TransferSpec spec;
  std::vector<bool> chosen;  // per class of the scenario
  std::filesystem::path out;
};

std::optional<IntoScenario> into_scenario(const EstimateArgs& args) {
  if (args.scenario.empty()) {
    for (const auto& [option, given] : {std::pair{"--map", !args.map.empty()}, {"--cost", !args.cost.empty()},
                                        {"--currency", !args.currency.empty()}, {"--at", !args.at.empty()},
                                        {"--classes", !args.classes.empty()}, {"--scenario-out", !args.scenario_out.empty()}})
      if (given) bad_argument(option, "needs --scenario (the scenario whose classes take the estimate)");
    return std::nullopt;
  }
  IntoScenario into{scenario::load_scenario(args.scenario), {}, {}, {}};
  if (args.map.empty()) bad_argument("--map", "needs an ALTERNATIVE=LOCATION for every location of the scenario");
  if (args.cost.empty()) bad_argument("--cost", "needs the utility of one unit of money paid (e.g. B_COST / 100): the incentive weight");
  for (const auto& word : args.map) into.spec.map.push_back(split_pair("--map", word, "ALTERNATIVE=LOCATION"));
  for (const auto& word : args.at) {
    const auto [column, text] = split_pair("--at", word, "COLUMN=VALUE");
    double value = 0.0;
    std::size_t used = 0;
    try {
      value = std::stod(text, &used);
    } catch (const std::exception&) {
    }
    if (used != text.size() || !std::isfinite(value)) bad_argument("--at", fmt::format("'{}': expected a number after =", word));
    into.spec.at.emplace_back(column, value);
  }
  into.spec.cost = args.cost;
  const scenario::Scenario& s = into.scenario;
  into.chosen.assign(s.classes.size(), args.classes.empty());
  for (const auto& name : args.classes) {
    const auto c = std::find_if(s.classes.begin(), s.classes.end(), [&](const auto& k) { return k.name == name; });
    if (c == s.classes.end())
      bad_argument("--classes", fmt::format("'{}' is not a class of {} (its classes: {})", name, args.scenario,
                                            fmt::join(s.class_names(), ", ")));
    into.chosen[static_cast<std::size_t>(c - s.classes.begin())] = true;
  }
  for (std::size_t c = 0; c < s.classes.size(); ++c)
    if (into.chosen[c] && !s.classes[c].measured.empty())
      bad_argument("--classes", fmt::format("{} learns measured attributes from the plant, which the estimate's attributes "
                                            "would replace: leave it out (--classes)", s.classes[c].name));
  if (!args.currency.empty())  // the scenario's own rule for the unit, before the estimation runs
    scenario::parse_scenario(scenario::with_top_level_scalar(s.source, args.scenario, "currency", args.currency, "classes"),
                             args.scenario);
  into.out = args.scenario_out.empty() ? std::filesystem::path(args.out) / "scenario.yaml" : std::filesystem::path(args.scenario_out);
  return into;
}

// Paragraphs as YAML comment lines of at most about 100 characters, continuation lines indented.
std::string comment_lines(const std::vector<std::string>& paragraphs) {
  std::string out;
  for (const auto& p : paragraphs) {
    std::string line = "#";
    for (std::size_t from = 0; from < p.size();) {
      std::size_t space = p.find(' ', from);
      if (space == std::string::npos) space = p.size();
      const std::string word = p.substr(from, space - from);
      if (line.size() > 4 && line.size() + 1 + word.size() > 100) {
        out += line + "\n";
        line = "#  ";
      }
      line += " " + word;
      from = space + 1;
    }
    out += line + "\n";
  }
  return out;
}

// The comment block above the classes: where the estimate came from and what it says.
std::string estimation_comment(const EstimateArgs& args, const IntoScenario& into, const estimate::Results& r,
                               const estimate::TransferredClass& t) {
  std::vector<std::string> classes;
  for (std::size_t c = 0; c < into.chosen.size(); ++c)
    if (into.chosen[c]) classes.push_back(into.scenario.classes[c].name);
  std::string pairs, at, estimates;
  for (const auto& [alternative, location] : into.spec.map) pairs += fmt::format("{}{} = {}", pairs.empty() ? "" : ", ", location, alternative);
  for (const auto& [column, value] : into.spec.at) at += fmt::format("{}{} = {}", at.empty() ? "" : ", ", column, value);
  for (const auto& p : r.fit.parameters)
    estimates += p.fixed ? fmt::format("{}{} {:.6g} (fixed)", estimates.empty() ? "" : "; ", p.name, p.value)
                         : fmt::format("{}{} {:.4g} ({:.2g})", estimates.empty() ? "" : "; ", p.name, p.value, p.robust_std_err);
  const std::string unit = args.currency.empty() ? "unit of money" : args.currency;
  std::vector<std::string> paragraphs{
      fmt::format("Drivers' utilities estimated by `ergopark estimate {} --model {}` ({}, {} observations, final LL "
                  "{:.3f}, rho-square {:.3f}), for the {} {}.",
                  args.data, args.model, r.model, r.observations, r.final_log_likelihood, r.rho_square,
                  classes.size() == 1 ? "class" : "classes", fmt::join(classes, ", ")),
      fmt::format("Each location has the utility of an alternative: {} (alternatives not mapped drop out, the odds "
                  "between the others unchanged).", pairs),
      fmt::format("The attributes are the model's regressors, in the data's units, averaged over the observations "
                  "where the alternative is available{}: put this network's values in their place to carry over the "
                  "tastes rather than the survey's average trip.", at.empty() ? "" : " (with " + at + " first)"),
      fmt::format("incentive_weight = -({}) = {:.6g} utils per {}: an incentive counts as the cost lowered by it.",
                  args.cost, t.incentive_weight, unit),
      "Estimates (robust std err): " + estimates + "."};
  if (t.incentive_weight_sd > 0.0)
    paragraphs.push_back(fmt::format("taste.incentive_weight_sd: the cost coefficient's spread, utils per {}.", unit));
  for (const auto& n : t.not_carried) paragraphs.push_back("Not carried: " + n + ".");
  return comment_lines(paragraphs);
}

// Writes the scenario with the estimated classes.
void write_scenario(const EstimateArgs& args, const IntoScenario& into, const estimate::ModelSpec& model,
                    const estimate::DataTable& table, const estimate::Design& design, const estimate::Results& results) {
  const scenario::Scenario& s = into.scenario;
  const estimate::TransferredClass t = estimate::transfer(model, table, design, results, into.spec, s.location_names());
  std::string text = estimate::scenario_text(s, into.chosen, t, estimation_comment(args, into, results, t), args.currency);
  text = scenario::with_network_from(text, s, into.out);
  scenario::parse_scenario(text, into.out.string());  // the file written must load: a failure here is ours
  if (into.out.has_parent_path()) std::filesystem::create_directories(into.out.parent_path());
  io::write_atomically(into.out, text);
  for (const auto& n : t.not_carried) spdlog::warn("{}: not carried into the scenario: {}", args.model, n);
  spdlog::info("scenario with the estimated drivers written to {} (next: ergopark check {})", into.out.string(), into.out.string());
}

}  // namespace

int command_estimate(const EstimateArgs& args) {
  const std::optional<IntoScenario> into = into_scenario(args);
  const estimate::ModelSpec model = estimate::read_model(args.model);
  const estimate::DataTable table = estimate::read_table(args.data);
  const estimate::Design design = estimate::make_design(model, table, args.segment);
  if (into) estimate::check_transfer(model, table, into->spec, into->scenario.location_names());
  std::vector<std::filesystem::path> inputs{args.data, args.model};
  if (into) {
    // The scenario written may replace the one read (as tune's may), never the data, model or network.
    const auto network = input_files(into->scenario, into->scenario.path);
    inputs.insert(inputs.end(), network.begin() + 1, network.end());
    check_output_file(into->out, inputs, "--scenario-out");
    inputs.push_back(into->scenario.path);
  }
  const estimate::Results results =
      estimate::estimate(model, design, {args.threads.value_or(default_threads()), args.segment});
  claim_output_directory(args.out, args.overwrite, inputs);
  const std::filesystem::path out(args.out);
  const estimate::ReportSources sources{args.data, args.model};
  const std::string md = estimate::markdown_report(results, sources);
  io::write_atomically(out / "estimates.md", md);
  io::write_atomically(out / "estimates.json", estimate::json_report(results, sources));
  io::write_atomically(out / "shares.csv", estimate::shares_csv(results));
  fmt::print("{}", md);
  if (into) write_scenario(args, *into, model, table, design, results);
  if (!results.fit.optimiser.converged) spdlog::warn("{}: the estimation did not converge: {}", args.model, results.fit.optimiser.message);
  spdlog::info("estimates in {} (estimates.md, estimates.json, shares.csv; plot: /usr/bin/python3 tools/plot_estimates.py {})",
               out.string(), out.string());
  return 0;
}

}  // namespace ergopark::app
