#pragma once
// The regression gate of `ergopark gate BASE NEW` between two results of the same scenario (ensemble or
// compare directories), metric by metric. Each result's runs.csv holds one observation per policy, run
// and signal (the run's window mean); the gate takes per metric the interval of mean(NEW) - mean(BASE),
// paired run by run when both results share their seed and run indices (common random numbers: run r
// drew the same random numbers in both), Welch's otherwise, and tests it against the metric's tolerance:
//   - equivalent: TOST (the difference lies within +-tolerance), Holm-corrected over the metrics tested;
//   - changed: the difference lies beyond the tolerance (stats::beyond_tolerance_p_value), Holm-corrected
//     likewise, so a gate of two results that differ only by their seeds raises a false alarm with
//     probability at most 1 - confidence, whatever the number of metrics;
//   - undecided: neither; the runs needed to decide are estimated with stats::runs_needed.
// Exit codes: 0 equivalent (every metric), 1 changed (some metric), 3 inconclusive, 2 results that cannot
// be compared (different policies or signals, fewer than 2 runs, a metric missing on one side).
#include "stats/output_analysis.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::analysis {

inline constexpr double kDefaultGateConfidence = 0.95;
inline constexpr double kDefaultRelativeTolerance = 0.05;

// One policy's rows of runs.csv: its run indices (ascending) and per signal the values in that order.
struct PolicyRuns {
  std::string name;
  std::vector<std::uint64_t> runs;
  std::vector<std::string> signals;           // in runs.csv's order
  std::vector<std::vector<double>> values;    // values[s][i]: signal s of run runs[i]
  const std::vector<double>* find(std::string_view signal) const;
};

// A result's runs.csv, and what its summary.json(s) say.
struct RunTable {
  std::string source;                   // what it was read from, for messages
  std::optional<std::uint64_t> seed;    // every policy's, if known and the same for all
  std::string scenario;                 // summary.json's scenario name, if known
  std::vector<PolicyRuns> policies;     // in runs.csv's order
  const PolicyRuns* find(std::string_view policy) const;
};

// runs.csv's text (`file` names it in messages): header policy,run,signal,value, then one value per
// policy, run and signal; every run of a policy must have every signal of that policy once. Throws
// scenario::InputError naming the file and line (and what was expected) otherwise. Seed unknown.
RunTable parse_run_table(std::string_view text, const std::string& file);

// A result: a directory (DIR/runs.csv; the seed from DIR/summary.json, else DIR/<policy>/summary.json
// of every policy) or a runs.csv file (its directory's summary files). InputError when unreadable.
RunTable read_run_table(const std::filesystem::path& path);

// A metric's tolerance: absolute, or relative to max(|base mean|, base std across runs) (a metric at
// zero, an error or a count of failures, would otherwise get no tolerance at all).
struct Tolerance {
  double value = kDefaultRelativeTolerance;
  bool relative = true;
};

struct GateSettings {
  double confidence = kDefaultGateConfidence;  // alpha = 1 - confidence
  Tolerance tolerance;                         // the default
  // Per metric, by name ("metric.cbd_vehicle_km") or policy-qualified ("controlled/occupancy.suburb1",
  // which wins over the plain name).
  std::map<std::string, Tolerance> tolerances;
  // Metrics to test, names or policy-qualified; empty: every signal of every policy except choices.*,
  // error.* and square_error.*, which is tested as rms_error.<location> = sqrt(square_error) per run.
  std::vector<std::string> metrics;
};

// Parses --tolerance values into settings: "P%" (the default, relative), "NAME=V" (absolute) or
// "NAME=P%" (relative for that metric). InputError (naming --tolerance) for anything else or a repeat.
void set_tolerances(GateSettings& settings, const std::vector<std::string>& texts);

enum class MetricVerdict { equivalent, changed, undecided };
const char* name(MetricVerdict verdict);

struct MetricResult {
  std::string policy, metric;
  std::size_t base_runs = 0, new_runs = 0;
  double base_mean = 0.0, new_mean = 0.0, base_std = 0.0;
  bool paired = false;
  bool identical = false;           // every difference exactly zero (or every value the same)
  stats::Interval difference;       // of mean(NEW) - mean(BASE), at the gate's confidence
  double tolerance = 0.0;
  std::string tolerance_rule;       // how it was set, e.g. "5% of |base mean|"
  double tost_p = 1.0, beyond_p = 1.0;
  MetricVerdict verdict = MetricVerdict::undecided;
  // Undecided: the runs per result at which the test that the observed difference points to (TOST when
  // within the tolerance, beyond it otherwise) would decide; nullopt when no count would.
  std::optional<std::size_t> runs_needed;
};

struct GateReport {
  std::string base_source, new_source;
  std::optional<std::uint64_t> base_seed, new_seed;
  std::string base_scenario, new_scenario;  // summary.json's names, if known
  double confidence = kDefaultGateConfidence;
  Tolerance default_tolerance;
  std::vector<MetricResult> metrics;
  std::vector<std::string> problems;  // why the results cannot be compared (then metrics is empty)
  std::string verdict;                // equivalent, changed, inconclusive or incomparable
  std::string verdict_line;           // "verdict: ..."
  std::optional<std::size_t> more_runs;  // inconclusive: about this many more runs per result
  int exit_code = 2;                  // 0, 1, 3, or 2 (incomparable)
};

// The gate: pure, logs nothing. Bad settings (a metric or tolerance that names nothing tested) are
// problems of the report too. std::invalid_argument for a confidence outside (0, 1); the command line
// takes [0.5, 1).
GateReport gate(const RunTable& base, const RunTable& next, const GateSettings& settings);

// The report as text (a table, the verdict line last) and as JSON.
std::string format_gate_report(const GateReport& report);
std::string gate_report_json(const GateReport& report);

}  // namespace ergopark::analysis
