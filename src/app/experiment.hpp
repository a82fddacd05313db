#pragma once
// Running a scenario's ensemble under a policy: the part every running command (ensemble, run, compare)
// shares. It wires the blocks (the loop, the plant, progress) and leaves their work to them: where the
// ensemble runs (process.hpp), what it writes (results.hpp), what a stop leaves (checkpoint.hpp). A stop
// keeps what finished and a checkpoint; a failure writes what finished before the error propagates.
#include "loop/ensemble.hpp"
#include "loop/feedback_loop.hpp"
#include "scenario/scenario.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::app {

// The ensemble's shape (runs, steps, seed; threads for abstract plants, worker processes for SUMO) and
// what the command asks besides.
struct RunSettings : loop::EnsembleShape {
  bool quiet = false;
  bool sumo_outputs = false;  // keep SUMO's outputs under DIR/sumo/
  bool trace = false;         // write every step of run 0 to DIR/trace.csv as it finishes
  sumo::Transport transport;
  std::vector<std::string> sumo_options;
  std::optional<double> max_day_wall_s;  // SUMO: a day slower than this fails its run
  // compare: a finished policy keeps its checkpoint (until the comparison is written), and a stop
  // suggests `resume_command` instead of `ergopark ensemble --resume DIR`.
  bool keep_checkpoint = false;
  std::string resume_command;
};

struct Outcome {
  loop::SignalLayout layout;
  loop::StepStatistics stats;
};

// Runs under the named policy (one of s.policies) and writes DIR/stats.csv and DIR/summary.json. If
// stopped by a signal, writes what finished plus DIR/checkpoint.json and throws loop::Interrupted; if a
// run fails, writes what finished and rethrows.
Outcome run_experiment(const scenario::Scenario& s, const std::string& scenario_path, RunSettings settings,
                       const std::filesystem::path& out, const std::string& policy = "controlled");

// Writes DIR/checkpoint.json of an experiment with nothing finished yet, so that a resume can start
// it (compare plans every policy before running the first).
void plan_experiment(const scenario::Scenario& s, const std::string& scenario_path, const RunSettings& settings,
                     const std::filesystem::path& out, const std::string& policy);

// What a checkpoint's text says, checked against what it claims (exit 2 naming the key when it is
// hand-edited, truncated or lists other inputs): the scenario, settings, policy and what was merged.
struct Resumption {
  scenario::Scenario scenario;
  std::string scenario_path, policy;
  RunSettings settings;
  std::optional<loop::StepStatistics> stats;
  std::size_t batches = 0;  // merged so far
};
Resumption read_checkpoint(std::string_view text, const std::filesystem::path& file);

// Continues the stopped experiment in DIR (its checkpoint.json names the scenario, policy and settings).
// With runs, a finished experiment that kept its checkpoint goes on to that many runs in all: run r keeps
// its seed and the batches their composition, so the result is that of an experiment of `runs` runs
// (compare's rounds); its runs so far must fill whole batches (runs_per_batch).
Outcome resume_experiment(const std::filesystem::path& out, bool quiet, std::optional<std::size_t> runs = std::nullopt);

// A finished `none` from an earlier compare in DIR (its kBaselineFile) that running again now could not change: the same
// scenario but for what `none` does not read (its policies, the suburbs' controllers), the same runs,
// steps, seed, window and SUMO options, every other input file unchanged (the fingerprints a resume
// checks). Its outcome and wall time, or nullopt (then it runs again).
inline constexpr const char* kBaselineFile = "baseline.json";  // a finished compare's none (SUMO), in its folder
struct KeptOutcome {
  Outcome outcome;
  double wall_s = 0.0;
};
std::optional<KeptOutcome> reusable_baseline(const std::filesystem::path& dir, const scenario::Scenario& s,
                                             const std::string& scenario_path, const RunSettings& settings);

// Writes a kept outcome into DIR as run_experiment would have (results, and the checkpoint compare keeps).
void write_kept(const KeptOutcome& kept, const scenario::Scenario& s, const std::string& scenario_path,
                const RunSettings& settings, const std::filesystem::path& out, const std::string& policy);

// Runs in a batch for this scenario: one for SUMO (a stop loses at most the runs in progress), else
// loop::kRunsPerBatch. Rounds of compare come in whole batches.
std::size_t runs_per_batch(const scenario::Scenario& s);

}  // namespace ergopark::app
