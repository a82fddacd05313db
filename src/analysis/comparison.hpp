#pragma once
// What `compare` writes: the policies of a scenario side by side on common random numbers, ranked for a
// planner, every number with its confidence interval. Per policy and run, over steps from_step..K-1
// (each run's window means, loop::RunWindow): the RMS error of each suburb's occupancy to its reference
// (events included), the day-to-day swing, the City's occupancy and congestion, the incentive paid and
// what it paid per car kept out of the CBD. Runs are the independent observations (Law & Kelton): each
// policy's mean gets a t interval, and its difference against `none` and against the top-ranked policy
// a paired one (run r of every policy shares its seed).
#include "loop/signals.hpp"
#include "loop/step_statistics.hpp"
#include "scenario/scenario.hpp"
#include "stats/output_analysis.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::analysis {

struct PolicyOutcome {
  std::string name;
  loop::SignalLayout layout;
  loop::StepStatistics stats;
};

// The name of the figure policies are ranked by (the suburbs' mean RMS error, or the City's).
inline constexpr const char* kRankingMetric = "rms_error";

// A precision asked of intervals: a half-width of `value`, relative to the mean (0.05 for 5 %) or in
// the metric's own unit.
struct Precision {
  double value = 0.05;
  bool relative = true;
  double half_width(double mean) const;
  std::string text() const;  // "5 %" or "0.5"
};

// What `compare --select-best` found (Kim & Nelson's procedure), for the tables.
struct Selection {
  std::size_t selected_index = 0;
  std::string metric;
  bool smallest = true;
  double delta = 0.0;
  std::size_t first_runs = 0;
  std::string selected;
  std::vector<std::optional<std::size_t>> eliminated_at;  // per policy, in the outcomes' order
  std::vector<std::size_t> runs_used;                     // per policy: the observations the procedure took
  // Runs of all policies together: the procedure's observations, the runs made (whole batches of an
  // abstract plant may make more than it takes), and the fixed design with the same guarantee.
  std::size_t runs_spent = 0, runs_made = 0, fixed_design_runs = 0;
  std::size_t steps = 0;                                  // per run (days on a day-to-day SUMO plant)
  bool truncated = false;  // --max-runs came first: the best mean among those left, without the guarantee
};

// Kim and Nelson's procedure KN on common random numbers, over policies whose runs `observe(p, n)`
// hands over: at least the first n values of policy p's metric, in run order (the caller runs more
// when it has fewer, in whole batches; values past n are ignored). Stops at max_runs without the
// guarantee (truncated: the best mean among those left). Fills all of Selection but the names, steps
// and runs made.
struct SelectionRequest {
  double confidence = 0.95;
  std::string metric;
  bool smallest = true;
  double delta = 0.0;
  std::size_t first_runs = 10, max_runs = 200;
};
using Observe = std::function<const std::vector<double>&(std::size_t policy, std::size_t runs)>;
Selection select_best(const SelectionRequest& request, std::size_t policies, const Observe& observe);

// What `compare --precision` did: the named intervals and whether they got that narrow.
struct PrecisionGoal {
  Precision precision;
  std::vector<std::string> metrics;
  std::size_t max_runs = 0;
  bool met = false;
};

struct ComparisonSettings {
  std::size_t from_step = 0;
  double confidence = 0.95;
  Precision precision;  // the precision runs-needed is stated for
  std::vector<std::string> headline;  // metrics whose runs-needed comparison.md states (default: its own)
  std::optional<Selection> selection;
  std::optional<PrecisionGoal> goal;
};

// One policy's observations: per metric, the values of its runs in run order.
struct Observations {
  std::vector<std::string> metrics;
  std::vector<std::vector<double>> runs;  // runs[metric][run]
  const std::vector<double>* find(const std::string& metric) const;
};
// The names of a run's window means (runs.csv's signals): loop::RunWindow's columns for the scenario.
std::vector<std::string> run_columns(const scenario::Scenario& s, const loop::SignalLayout& layout);

// Each run's window means (runs.csv's signals) and the figures derived from them run by run: the RMS
// error per location (the root of its mean square error), the ranking metric, commuters to the City,
// incentive paid and fee charged (from the window means where the plant does not measure them).
Observations observations(const scenario::Scenario& s, const PolicyOutcome& o);

// The widest half-width, relative to `precision`, among the named metrics' intervals (each policy's
// mean and its difference against none), and the runs each needs: what `compare --precision` runs until.
struct PrecisionCheck {
  bool met = true;
  std::size_t runs_needed = 0;  // the most any named interval needs (at least the runs made)
};
PrecisionCheck check_precision(const std::vector<Observations>& policies, const std::vector<std::string>& metrics,
                               const Precision& precision, double confidence);

// comparison.csv: policy, metric, n, mean, std, the interval, and the paired differences against none and
// against the top-ranked policy with their intervals.
std::string comparison_csv(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                           const ComparisonSettings& settings);
// comparison.md: the ranking with intervals and ties, runs needed, the selection if any, then every
// signal with its change against `none` (the first outcome) and whether it is more than noise.
std::string comparison_markdown(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                                const ComparisonSettings& settings);
// comparison.json: the same numbers, per policy and metric.
nlohmann::json comparison_json(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                               const ComparisonSettings& settings);

}  // namespace ergopark::analysis
