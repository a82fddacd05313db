#include "app/gate_command.hpp"

#include "app/arguments.hpp"
#include "app/output_paths.hpp"
#include "io/atomic_write.hpp"
#include "scenario/input_error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

namespace ergopark::app {

namespace fs = std::filesystem;
using scenario::InputError;
using scenario::Problem;

CLI::App* add_gate_command(CLI::App& app, GateArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "gate", "Regression gate: compare two results of the same scenario (ensemble or compare directories, from "
              "their runs.csv) metric by metric; exit 0 equivalent, 1 changed, 3 inconclusive (more runs needed), "
              "2 not comparable");
  sub->add_option("base", args.base, "The baseline: a directory written by `ergopark ensemble` or `compare`")
      ->required();
  sub->add_option("new", args.next, "The result to check against it (same scenario and policies)")->required();
  sub->add_option("--metrics", args.metrics,
                  "Metrics to test, names or policy/name (controlled/occupancy.suburb1); default: every signal but "
                  "choices.*, error.* and square_error.*, tested as rms_error.<location>")
      ->delimiter(',')
      ->allow_extra_args(false);
  sub->add_option("--tolerance", args.tolerances,
                  "P% (relative, default 5%: times max(|base mean|, base std across runs), so that a metric at zero "
                  "gets a tolerance too) or NAME=ABS (absolute, for metric NAME or policy/NAME, e.g. "
                  "metric.cbd_vehicle_km=2.5; NAME=P% is relative); repeatable")
      ->allow_extra_args(false);
  sub->add_option("--confidence", args.confidence, "Confidence of the intervals and tests (alpha = 1 - confidence)")
      ->capture_default_str()
      ->check(confidence_check());
  sub->add_option("--json", args.json, "Also write the report as JSON to this file");
  return sub;
}

int command_gate(const GateArgs& args) {
  analysis::GateSettings settings;
  settings.confidence = args.confidence;
  analysis::set_tolerances(settings, args.tolerances);
  settings.metrics = args.metrics;
  if (!args.json.empty()) check_output_file(args.json, {}, "--json");
  const analysis::RunTable base = analysis::read_run_table(args.base);
  const analysis::RunTable next = analysis::read_run_table(args.next);
  const analysis::GateReport report = analysis::gate(base, next, settings);
  if (!args.json.empty()) {
    const fs::path file(args.json);
    // Exit 1 is "changed" here: a report that cannot be written must not read as one.
    try {
      if (file.has_parent_path()) fs::create_directories(file.parent_path());
      io::write_atomically(file, analysis::gate_report_json(report));
    } catch (const std::exception& e) {
      throw InputError({Problem{"command line", 0, 0, "--json", fmt::format("cannot write the report: {}", e.what())}});
    }
  }
  if (report.exit_code == 2) {
    std::vector<Problem> problems;
    for (const std::string& p : report.problems)
      problems.push_back(Problem{"gate", 0, 0, "", fmt::format("BASE {} and NEW {} cannot be compared: {}",
                                                               report.base_source, report.new_source, p)});
    throw InputError(problems);
  }
  fmt::print("{}", analysis::format_gate_report(report));
  return report.exit_code;
}

}  // namespace ergopark::app
