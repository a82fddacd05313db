#include "app/commands.hpp"

#include "abstract/abstract_plant.hpp"
#include "analysis/comparison.hpp"
#include "analysis/loop_analysis.hpp"
#include "app/arguments.hpp"
#include "app/diagnose_command.hpp"
#include "app/estimate.hpp"
#include "app/experiment.hpp"
#include "app/gate_command.hpp"
#include "app/inputs.hpp"
#include "app/network.hpp"
#include "app/output.hpp"
#include "app/output_paths.hpp"
#include "app/process.hpp"
#include "app/progress.hpp"
#include "app/results.hpp"
#include "app/tune.hpp"
#include "choice/logit.hpp"
#include "io/atomic_write.hpp"
#include "loop/ensemble.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "sumo/plant_factory.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <complex>
#include <filesystem>
#include <thread>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;
using scenario::InputError;
using scenario::Problem;

constexpr const char* kVersion = ERGOPARK_VERSION;

// What every running command shares: how much to run and how to reach SUMO.
struct RunArgs {
  std::string scenario;
  std::string out;
  std::optional<std::size_t> runs, steps, threads;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
  bool overwrite = false;     // replace a non-empty --out
  bool sumo_outputs = false;  // keep SUMO's own outputs under DIR/sumo/
  bool gui = false;
  std::optional<std::string> connect;
  std::optional<double> connect_timeout_s;
  std::vector<std::string> sumo_options;
  std::optional<double> max_day_wall_s;
  std::optional<std::size_t> workers;
  std::optional<std::string> resume;
  std::string policy = "controlled";        // ensemble, run
  std::vector<std::string> policies;        // compare (default: every policy of the scenario)
  std::optional<std::size_t> from_step;     // compare's window
};

// compare's statistics: the confidence of its intervals, and how many runs it makes.
struct CompareArgs {
  double confidence = 0.95;
  std::vector<std::string> metrics;
  std::optional<std::string> precision;
  std::optional<std::size_t> max_runs;
  bool select_best = false;
  std::optional<double> delta;
  std::string metric = analysis::kRankingMetric;
  bool larger_is_better = false;
  std::size_t first_runs = 10;
  bool first_runs_given = false;
};

// The first round of `--precision` without --runs, and the most runs either sequential design makes
// without --max-runs.
constexpr std::size_t kDefaultFirstRuns = 10;
constexpr std::size_t kDefaultMaxRuns = 200;

// --precision P: "5%" (relative to the mean) or "0.5" (in the metric's unit); exit 2 otherwise.
analysis::Precision parse_precision(const std::string& text) {
  const bool relative = !text.empty() && text.back() == '%';
  const std::string number = relative ? text.substr(0, text.size() - 1) : text;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || !std::isfinite(value) || value <= 0.0 || (relative && value >= 100.0))
    bad_argument("--precision", fmt::format("expected a relative half-width such as 5% (above 0 %, below 100 %) or an "
                                            "absolute one above 0 in the metric's unit, found '{}'", text));
  return relative ? analysis::Precision{value / 100.0, true} : analysis::Precision{value, false};
}

// Theorem 1's precondition (the blocks alone) and the linearised closed loop (blocks + drivers),
// reported apart: the first can hold while the second herds, as with the paper's gains.
int command_check(const std::string& path, bool json) {
  const scenario::Scenario s = scenario::load_scenario(path);
  const analysis::LoopReport report = analysis::analyse_loop(s);
  if (json) {
    fmt::print("{}\n", analysis::report_json(s, report).dump(2));
    return 0;
  }
  fmt::print("{}: scenario '{}' is valid: {} in {}, {} and the city '{}'\n", path, s.name,
             counted(s.num_drivers(), "driver", "drivers"), counted(s.classes.size(), "class", "classes"),
             counted(s.suburbs.size(), "suburb", "suburbs"), s.city);
  for (const auto& sub : s.suburbs) {
    const auto& c = sub.control.controller.system();
    const auto& f = sub.control.filter;
    fmt::print("  {}: reference {}\n", sub.name, sub.control.reference);
    fmt::print("    controller {}: poles {}; spectral radius {:.6g}: {}\n", scenario::name(sub.controller_kind), analysis::format_poles(c.poles(), 6),
               c.spectral_radius(), c.is_stable() ? "stable" : "NOT stable");
    fmt::print("    filter {}: poles {}; spectral radius {:.6g}: {}\n", scenario::name(sub.filter_kind), analysis::format_poles(f.poles(), 6),
               f.spectral_radius(), f.is_stable() ? "stable" : "NOT stable");
    for (const auto* block : {&c, &f}) {
      if (block->is_stable()) continue;
      const bool marginal = block->spectral_radius() <= 1.0 + 1e-12;
      spdlog::warn("suburb {}: the {} {} spectral radius {:.6g}{}", sub.name, block == &c ? "controller" : "filter",
                   marginal ? "is only marginally stable:" : "is unstable:", block->spectral_radius(),
                   marginal && sub.controller_kind == scenario::ControllerKind::pi && block == &c
                       ? " (a PI controller integrates the error; the paper prefers the lag controller)"
                       : "");
    }
  }
  if (s.city_control.reference)
    fmt::print("  {}: reference {:.4g}{} for the policies that regulate it; filter poles {}\n", s.city,
               *s.city_control.reference, s.city_share ? fmt::format(" ({:.3g} of the drivers)", *s.city_share) : "",
               analysis::format_poles(s.city_control.filter.poles(), 6));
  fmt::print("{}", analysis::format_report(s, report));
  if (s.sumo)
    if (const auto warning = sumo::insertion_warning(*s.sumo, s.num_drivers())) spdlog::warn("{}: {}", path, *warning);
  if (!report.loop.stable)
    spdlog::warn("{}: the linearised closed loop is unstable; it herds instead of holding the references", path);
  for (const auto& c : report.all_or_nothing)
    spdlog::warn("{}: class {} is all-or-nothing at pi* (99 % or more in one place, or 1 % or less in the City): "
                 "incentives move all of it or none; check its utilities (or estimate them: ergopark estimate)",
                 path, c);
  return 0;
}

// The window's first step by default: the first micro day of a study settled in meso, else the second half.
std::size_t first_window_step(const scenario::Scenario& s, std::size_t steps) {
  return s.sumo && s.sumo->meso_days > 0 ? s.sumo->meso_days : steps / 2;
}

RunSettings settings_for(const scenario::Scenario& s, const RunArgs& args, std::size_t default_runs) {
  RunSettings r;
  r.runs = args.runs.value_or(default_runs);
  r.seed = args.seed.value_or(s.ensemble.seed);
  r.threads = args.threads.value_or(default_threads());
  r.workers = args.workers.value_or(default_threads());
  std::size_t default_steps = s.ensemble.steps;
  if (s.sumo && s.sumo->time_scale == sumo::TimeScale::within_day) default_steps = sumo::periods_per_day(*s.sumo);
  r.steps = args.steps.value_or(default_steps);
  // The scenario's defaults face the same limits as the options.
  check_count("--runs", r.runs, kRuns);
  check_count("--steps", r.steps, kSteps);
  if (s.sumo && s.sumo->meso_days >= r.steps)
    bad_argument("--days", fmt::format("expected more days than the scenario's {} meso_days (what a study measures "
                                       "runs in micro), found {}",
                                       s.sumo->meso_days, r.steps));
  r.window_from = first_window_step(s, r.steps);
  r.quiet = args.quiet;
  r.sumo_outputs = args.sumo_outputs;
  r.transport = transport_for(args.gui, args.connect, args.connect_timeout_s);
  check_sumo_options("command line", args.sumo_options);
  r.sumo_options = args.sumo_options;
  if (args.max_day_wall_s && !s.sumo)
    bad_argument("--max-day-wall-s", "expected a SUMO scenario (an abstract step takes microseconds)");
  r.max_day_wall_s = args.max_day_wall_s;
  return r;
}

scenario::Scenario load(const RunArgs& args) {
  if (args.scenario.empty()) bad_argument("scenario", "expected a scenario file (or --resume DIR)");
  return scenario::load_scenario(args.scenario);
}

// --resume continues what the checkpoint records; other settings would be silently ignored, so they
// are refused (only --quiet is the caller's).
void refuse_with_resume(const RunArgs& args) {
  std::vector<std::string> given;
  if (!args.scenario.empty()) given.push_back("a scenario (" + args.scenario + ")");
  if (!args.out.empty()) given.push_back("--out");
  if (args.overwrite) given.push_back("--overwrite");
  if (args.runs) given.push_back("--runs");
  if (args.steps) given.push_back("--steps");
  if (args.seed) given.push_back("--seed");
  if (args.threads) given.push_back("--threads");
  if (args.workers) given.push_back("--workers");
  if (args.sumo_outputs) given.push_back("--sumo-outputs");
  if (args.gui) given.push_back("--gui");
  if (args.connect) given.push_back("--connect");
  if (args.connect_timeout_s) given.push_back("--connect-timeout-s");
  if (!args.sumo_options.empty()) given.push_back("--sumo-option");
  if (args.max_day_wall_s) given.push_back("--max-day-wall-s");
  if (!given.empty())
    bad_argument("--resume", fmt::format("the checkpoint fixes scenario and settings; found also {}", fmt::join(given, ", ")));
}

// `ensemble`, or with single_run `run` (one run, every finished step in DIR/trace.csv, SUMO's outputs
// under DIR/sumo/); either continues an interrupted experiment with --resume.
int command_ensemble(const RunArgs& args, bool single_run) {
  if (args.resume) {
    refuse_with_resume(args);
    if (writes_outputs()) lock_output_directory(*args.resume, "--resume");
    resume_experiment(*args.resume, args.quiet);
    return 0;
  }
  if (args.out.empty()) bad_argument("--out", "expected an output directory");
  const scenario::Scenario s = load(args);
  RunSettings settings = settings_for(s, args, single_run ? 1 : s.ensemble.runs);
  s.feedback_loop(args.policy);  // an unknown policy is bad input: say so before anything is created
  if (writes_outputs()) claim_output_directory(args.out, args.overwrite, input_files(s, args.scenario));
  settings.sumo_outputs = settings.sumo_outputs || single_run;
  settings.trace = single_run;
  run_experiment(s, args.scenario, settings, args.out, args.policy);
  return 0;
}

// Writes DIR/comparison.csv and DIR/comparison.md, then drops what let an interrupted comparison
// resume (compare.json and the policies' checkpoints), but for a SUMO scenario's none, whose checkpoint
// becomes what a later compare into DIR may keep (reusable_baseline); an abstract none runs again in
// less time than reading it back would take.
void write_comparison(const fs::path& out, const scenario::Scenario& s, const std::vector<analysis::PolicyOutcome>& outcomes,
                      const analysis::ComparisonSettings& settings) {
  std::vector<RunRows> rows;
  for (const auto& o : outcomes) rows.push_back({o.name, &o.stats});
  write_runs_csv(out / "runs.csv", analysis::run_columns(s, outcomes.front().layout), rows);
  io::write_atomically(out / "comparison.csv", analysis::comparison_csv(s, outcomes, settings));
  io::write_atomically(out / "comparison.json", analysis::comparison_json(s, outcomes, settings).dump(2) + "\n");
  io::write_atomically(out / "comparison.md", analysis::comparison_markdown(s, outcomes, settings));
  for (const auto& o : outcomes)
    if (o.name == "none" && s.sumo) fs::rename(out / o.name / "checkpoint.json", out / o.name / kBaselineFile);
    else fs::remove(out / o.name / "checkpoint.json");
  fs::remove(out / "compare.json");
  spdlog::info("comparison of {} policies in {} (comparison.md, comparison.csv, comparison.json, runs.csv)",
               outcomes.size(), out.string());
}

// What compare was asked besides its policies: the window and confidence of its tables, and how many
// runs it makes: a fixed number, in rounds until a precision (--precision), or as Kim and Nelson's
// procedure decides (--select-best). Recorded in compare.json, so that a resume finishes the same study.
struct StudyDesign {
  std::size_t from_step = 0;
  double confidence = 0.95;
  std::vector<std::string> metrics;        // named by --metrics (runs-needed, --precision)
  std::optional<analysis::Precision> precision;  // --precision
  std::size_t max_runs = 0;                // --precision, --select-best
  bool select_best = false;
  std::string metric = analysis::kRankingMetric;  // --select-best's
  bool larger_is_better = false;
  double delta = 0.0;
  std::size_t first_runs = 0;

  nlohmann::json to_json() const {
    nlohmann::json j = {{"from_step", from_step}, {"confidence", confidence}, {"metrics", metrics},
                        {"max_runs", max_runs},   {"select_best", select_best}, {"metric", metric},
                        {"larger_is_better", larger_is_better}, {"delta", delta}, {"first_runs", first_runs}};
    j["precision"] = precision ? nlohmann::json{{"value", precision->value}, {"relative", precision->relative}}
                               : nlohmann::json();
    return j;
  }
  static StudyDesign from_json(const nlohmann::json& j, const fs::path& file) {
    StudyDesign d;
    d.from_step = checkpoint_count(j, "from_step", kSteps, file);
    d.confidence = checkpoint_value<double>(j, "confidence", "a number", file);
    d.metrics = checkpoint_value<std::vector<std::string>>(j, "metrics", "a list of metric names", file);
    d.max_runs = checkpoint_count(j, "max_runs", {0, kRuns.max, "runs"}, file);
    d.select_best = checkpoint_value<bool>(j, "select_best", "true or false", file);
    d.metric = checkpoint_value<std::string>(j, "metric", "a metric name", file);
    d.larger_is_better = checkpoint_value<bool>(j, "larger_is_better", "true or false", file);
    d.delta = checkpoint_value<double>(j, "delta", "a number", file);
    d.first_runs = checkpoint_count(j, "first_runs", {0, kRuns.max, "runs"}, file);
    const auto p = j.value("precision", nlohmann::json());
    if (!p.is_null())
      d.precision = analysis::Precision{checkpoint_value<double>(p, "value", "a number", file),
                              checkpoint_value<bool>(p, "relative", "true or false", file)};
    return d;
  }
};

std::size_t whole_batches(std::size_t runs, std::size_t per_batch) {
  return (runs + per_batch - 1) / per_batch * per_batch;
}

// A metric named on the command line, as the comparison knows it (exit 2 naming the option otherwise).
std::string known_metric(const analysis::Observations& o, const std::string& option, const std::string& name) {
  if (o.find(name)) return name;
  if (o.find("metric." + name)) return "metric." + name;
  std::vector<std::string> names;
  for (const auto& m : o.metrics)
    if (m.rfind("choices.", 0) != 0) names.push_back(m);
  bad_argument(option, fmt::format("no metric '{}'; expected one of {}", name, fmt::join(names, ", ")));
}

// The policies' outcomes after their first round (run, or resumed from their checkpoints), taken on as
// the design asks: in rounds to a precision, or by Kim and Nelson's procedure. Each step is a pure
// function of the runs so far, so a resumed study decides exactly as an uninterrupted one.
std::vector<analysis::PolicyOutcome> carry_on(const scenario::Scenario& s, const fs::path& out, const StudyDesign& d,
                                              std::vector<analysis::PolicyOutcome> outcomes, bool quiet,
                                              analysis::ComparisonSettings& settings) {
  const std::size_t per_batch = runs_per_batch(s);
  const auto extend = [&](std::size_t p, std::size_t runs) {
    if (outcomes[p].stats.runs() >= runs) return;
    Outcome o = resume_experiment(out / outcomes[p].name, quiet, runs);
    outcomes[p].stats = std::move(o.stats);
  };
  const auto observed = [&] {
    std::vector<analysis::Observations> obs;
    for (const auto& o : outcomes) obs.push_back(analysis::observations(s, o));
    return obs;
  };
  if (d.precision) {
    std::vector<std::string> metrics;
    for (const auto& m : d.metrics.empty() ? std::vector<std::string>{analysis::kRankingMetric} : d.metrics)
      metrics.push_back(known_metric(analysis::observations(s, outcomes.front()), "--metrics", m));
    for (;;) {
      // A round interrupted half-way left some policies ahead: the others catch up first.
      std::size_t runs = 0;
      for (const auto& o : outcomes) runs = std::max(runs, o.stats.runs());
      for (std::size_t p = 0; p < outcomes.size(); ++p) extend(p, runs);
      const analysis::PrecisionCheck check = analysis::check_precision(observed(), metrics, *d.precision, d.confidence);
      settings.goal = analysis::PrecisionGoal{*d.precision, metrics, d.max_runs, check.met};
      if (check.met || runs >= d.max_runs) break;
      const std::size_t next = std::min(d.max_runs, whole_batches(std::max(check.runs_needed, runs + 1), per_batch));
      spdlog::info("--precision {}: {} runs are not enough; about {} needed, running to {}", d.precision->text(), runs,
                   check.runs_needed == std::numeric_limits<std::size_t>::max() ? std::string("unboundedly many")
                                                                                : fmt::format("{}", check.runs_needed),
                   next);
      for (std::size_t p = 0; p < outcomes.size(); ++p) extend(p, next);
    }
  }
  if (d.select_best) {
    analysis::SelectionRequest request{d.confidence, known_metric(analysis::observations(s, outcomes.front()), "--metric", d.metric),
                             !d.larger_is_better, d.delta, d.first_runs, d.max_runs};
    std::vector<std::vector<double>> values(outcomes.size());
    const auto observe = [&](std::size_t p, std::size_t runs) -> const std::vector<double>& {
      if (outcomes[p].stats.runs() < runs || values[p].empty()) {
        extend(p, std::min(d.max_runs, whole_batches(runs, per_batch)));
        values[p] = *analysis::observations(s, outcomes[p]).find(request.metric);
      }
      return values[p];
    };
    analysis::Selection sel = analysis::select_best(request, outcomes.size(), observe);
    sel.selected = outcomes[sel.selected_index].name;
    sel.steps = outcomes.front().stats.steps();
    for (const auto& o : outcomes) sel.runs_made += o.stats.runs();
    settings.selection = sel;
  }
  return outcomes;
}

// The comparison of a study's outcomes, as its design asks.
analysis::ComparisonSettings comparison_settings(const StudyDesign& d) {
  analysis::ComparisonSettings c;
  c.from_step = d.from_step;
  c.confidence = d.confidence;
  if (d.precision) c.precision = *d.precision;
  c.headline = d.metrics;
  return c;
}

// `compare --resume DIR`: every policy continues from its checkpoint (a finished one returns at once,
// one not begun starts), the study goes on as its design asks, then the comparison is written, as by an
// uninterrupted compare.
int finish_comparison(const fs::path& out, bool quiet) {
  const fs::path file = out / "compare.json";
  const std::string text =
      scenario::read_input_file(file.string(), "no interrupted comparison to resume (not written by compare?)");
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.contains("scenario_text") || !j.contains("policies") || !j.contains("design"))
    throw InputError({Problem{file.string(), 0, 0, "", "no interrupted comparison to resume (not written by compare?)"}});
  const auto path = checkpoint_value<std::string>(j, "scenario_path", "a path", file);
  const scenario::Scenario s =
      scenario::parse_scenario(checkpoint_value<std::string>(j, "scenario_text", "a scenario's text", file), path);
  const auto policies = checkpoint_value<std::vector<std::string>>(j, "policies", "a list of policy names", file);
  const StudyDesign design = StudyDesign::from_json(j.at("design"), file);
  std::vector<analysis::PolicyOutcome> outcomes;
  for (const auto& p : policies) {
    Outcome o = resume_experiment(out / p, quiet);
    outcomes.push_back({p, std::move(o.layout), std::move(o.stats)});
  }
  analysis::ComparisonSettings settings = comparison_settings(design);
  outcomes = carry_on(s, out, design, std::move(outcomes), quiet, settings);
  if (writes_outputs()) write_comparison(out, s, outcomes, settings);
  return 0;
}

// The design a compare's options ask for (exit 2 for options that contradict).
StudyDesign study_design(const RunArgs& args, const CompareArgs& c, const scenario::Scenario& s,
                         RunSettings& settings) {
  StudyDesign d;
  d.from_step = args.from_step.value_or(first_window_step(s, settings.steps));
  d.confidence = c.confidence;
  d.metrics = c.metrics;
  const std::size_t per_batch = runs_per_batch(s);
  if (on_mpi() && (c.precision || c.select_best))
    bad_argument(c.precision ? "--precision" : "--select-best",
                 "the sequential designs run on threads or worker processes, not MPI ranks (run a fixed --runs there)");
  if (c.precision && c.select_best)
    bad_argument("--precision", "expected either --precision or --select-best, not both");
  if (c.max_runs && !c.precision && !c.select_best)
    bad_argument("--max-runs", "expected --precision or --select-best (a fixed compare runs --runs)");
  d.max_runs = c.max_runs.value_or(kDefaultMaxRuns);
  if (c.precision) {
    d.precision = parse_precision(*c.precision);
    // Rounds come in whole batches, so that run r's batch is the same whatever the rounds.
    settings.runs = whole_batches(args.runs.value_or(kDefaultFirstRuns), per_batch);
    if (settings.runs < 2) settings.runs = whole_batches(2, per_batch);
    if (settings.runs > d.max_runs)
      bad_argument("--max-runs", fmt::format("expected at least the first round's {} runs", settings.runs));
  }
  if (c.select_best) {
    if (args.runs)
      bad_argument("--runs", "expected no --runs with --select-best (the procedure decides; --first-runs is its "
                             "first stage)");
    if (!c.delta)
      bad_argument("--delta", "--select-best needs the indifference zone: the smallest difference worth detecting, "
                              "in the metric's unit");
    d.select_best = true;
    d.metric = c.metric;
    d.larger_is_better = c.larger_is_better;
    d.delta = *c.delta;
    d.first_runs = c.first_runs;
    settings.runs = std::min(d.max_runs, whole_batches(c.first_runs, per_batch));
    if (c.first_runs > d.max_runs)
      bad_argument("--max-runs", fmt::format("expected at least --first-runs ({})", c.first_runs));
  } else if (c.delta || c.metric != analysis::kRankingMetric || c.larger_is_better || c.first_runs_given) {
    bad_argument("--delta", "--delta, --metric, --larger-is-better and --first-runs go with --select-best");
  }
  return d;
}

// The same demand and random numbers under each policy (common random numbers: run r of every policy
// draws from make_rng(seed, r), and every decision consumes the same draws whatever its outcome).
// Every policy is planned (a checkpoint with nothing finished) before the first runs, so that an
// interrupted comparison resumes with `compare --resume DIR`.
int command_compare(const RunArgs& args, const CompareArgs& c) {
  if (args.resume) {
    refuse_with_resume(args);
    if (writes_outputs()) lock_output_directory(*args.resume, "--resume");
    return finish_comparison(*args.resume, args.quiet);
  }
  if (args.out.empty()) bad_argument("--out", "expected an output directory");
  const scenario::Scenario s = load(args);
  // none first: every change is against it.
  std::vector<std::string> policies{"none"};
  for (const std::string& name : args.policies.empty() ? s.policy_names() : args.policies) {
    s.feedback_loop(name);  // throws InputError for a policy the scenario does not have
    if (std::find(policies.begin(), policies.end(), name) == policies.end()) policies.push_back(name);
  }
  if (c.select_best && policies.size() < 2)
    bad_argument("--select-best", "expected at least two policies to choose from");
  RunSettings settings = settings_for(s, args, s.ensemble.runs);
  if (args.from_step && *args.from_step >= settings.steps)
    bad_argument("--from-step", fmt::format("expected a step before the last ({}), found {}", settings.steps - 1,
                                            *args.from_step));
  const StudyDesign design = study_design(args, c, s, settings);
  settings.window_from = design.from_step;
  // Metrics named are checked before anything runs (their names do not depend on the runs).
  const analysis::Observations names = analysis::observations(s, analysis::PolicyOutcome{"none", s.signal_layout(s.plant_metrics()), {}});
  for (const auto& m : design.metrics) known_metric(names, "--metrics", m);
  if (design.select_best) known_metric(names, "--metric", design.metric);
  const fs::path out(args.out);
  settings.keep_checkpoint = true;
  settings.resume_command = "ergopark compare --resume " + out.string();
  // An earlier compare into the folder being overwritten may have run the very same baseline (a compare
  // that changes only the policies): kept, not run again. Not over MPI, where rank 0 alone rewrites the
  // folder while the others would read it.
  const std::optional<KeptOutcome> kept =
      args.overwrite && !on_mpi() ? reusable_baseline(out / "none", s, args.scenario, settings) : std::nullopt;
  if (writes_outputs()) claim_output_directory(out, args.overwrite, input_files(s, args.scenario));
  if (writes_outputs()) {
    for (const auto& name : policies) plan_experiment(s, args.scenario, settings, out / name, name);
    io::write_atomically(out / "compare.json",
                         nlohmann::json{{"scenario_path", fs::absolute(args.scenario).lexically_normal().string()},
                                        {"scenario_text", s.source},
                                        {"policies", policies},
                                        {"design", design.to_json()}}
                                 .dump(2) +
                             "\n");
  }
  std::vector<analysis::PolicyOutcome> outcomes;
  for (const auto& name : policies) {
    if (name == "none" && kept) {
      write_kept(*kept, s, args.scenario, settings, out / name, name);
      spdlog::info("none: kept from the earlier compare in {} ({}; its scenario but for policies and "
                   "controllers, its settings and its other inputs are unchanged), not run again",
                   out.string(), counted(settings.runs, "run", "runs"));
      outcomes.push_back({name, kept->outcome.layout, kept->outcome.stats});
      continue;
    }
    Outcome o = run_experiment(s, args.scenario, settings, out / name, name);
    outcomes.push_back({name, std::move(o.layout), std::move(o.stats)});
  }
  analysis::ComparisonSettings comparison = comparison_settings(design);
  outcomes = carry_on(s, out, design, std::move(outcomes), args.quiet, comparison);
  if (writes_outputs()) write_comparison(out, s, outcomes, comparison);
  return 0;
}

struct ProbabilityArgs {
  std::string scenario;
  std::string out;
  double max_incentive = 10.0;
  std::size_t points = 41;
};

// Choice probabilities of each class (at its mean tastes) on a grid of the first two suburbs'
// incentives, the others held at 0: the data of the paper's Fig. 3.
int command_probabilities(const ProbabilityArgs& args) {
  const scenario::Scenario s = scenario::load_scenario(args.scenario);
  const std::size_t grid_suburbs = std::min<std::size_t>(2, s.suburbs.size());
  const loop::SignalLayout layout = s.signal_layout();
  const std::vector<std::string> locations = layout.locations();

  fmt::memory_buffer csv;
  fmt::format_to(std::back_inserter(csv), "class");
  for (std::size_t j = 0; j < grid_suburbs; ++j) fmt::format_to(std::back_inserter(csv), ",incentive.{}", s.suburbs[j].name);
  for (const auto& l : locations) fmt::format_to(std::back_inserter(csv), ",p.{}", l);
  fmt::format_to(std::back_inserter(csv), "\n");

  std::vector<double> incentive(s.suburbs.size(), 0.0), p(locations.size());
  const std::size_t n2 = grid_suburbs == 2 ? args.points : 1;
  for (auto c : s.classes) {
    c.taste = {};  // mean tastes
    c.count = 1;
    random::Rng unused = random::make_rng(0, 0);
    const choice::Population one(std::span(&c, 1), unused);
    for (std::size_t a = 0; a < args.points; ++a)
      for (std::size_t b = 0; b < n2; ++b) {
        const double step = args.max_incentive / static_cast<double>(args.points - 1);
        incentive[0] = static_cast<double>(a) * step;
        if (grid_suburbs == 2) incentive[1] = static_cast<double>(b) * step;
        one.driver_utilities(0, incentive, p);
        choice::logit_probabilities(p, p);
        fmt::format_to(std::back_inserter(csv), "{}", c.name);
        for (std::size_t j = 0; j < grid_suburbs; ++j) fmt::format_to(std::back_inserter(csv), ",{}", incentive[j]);
        for (double v : p) fmt::format_to(std::back_inserter(csv), ",{}", v);
        fmt::format_to(std::back_inserter(csv), "\n");
      }
  }
  const fs::path out(args.out);
  check_output_file(out, input_files(s, args.scenario), "--out");
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  io::write_atomically(out, fmt::to_string(csv));
  spdlog::info("choice probabilities of {} classes on a {}-point grid written to {}", s.classes.size(), args.points,
               out.string());
  return 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"ergopark: feedback-controlled incentives that steer where commuters park.\n"
               "Each suburb's authority runs a stable controller on the filtered error between its reference\n"
               "and the realised occupancy; drivers choose by multinomial logit (see README.md and docs/)."};
  app.set_version_flag("--version", std::string("ergopark ") + kVersion);
  app.require_subcommand(1);
  app.footer("Examples:\n"
             "  ergopark check scenarios/paper.yaml\n"
             "  ergopark tune scenarios/paper.yaml --out scenarios/paper-tuned.yaml\n"
             "  ergopark ensemble scenarios/paper.yaml --out out/paper\n"
             "  ergopark ensemble scenarios/paper.yaml --out out/quick --runs 100 --steps 200 --seed 7\n"
             "  ergopark run scenarios/small.yaml --out out/small --days 10\n"
             "  ergopark compare scenarios/small.yaml --out out/compare\n"
             "  ergopark compare scenarios/small.yaml --out out/compare --select-best --delta 2\n"
             "  ergopark gate out/baseline out/compare\n"
             "Exit codes: 0 success, 1 failure while running, 2 bad input (scenario or arguments); gate: 0\n"
             "equivalent, 1 changed, 3 inconclusive, 2 results that cannot be compared.");

  std::string check_path;
  bool check_json = false;
  CLI::App* check = app.add_subcommand(
      "check", "Validate a scenario; print each controller's and filter's poles, whether Theorem 1's stability "
               "precondition holds, and the closed loop linearised at the operating point pi*: its poles, "
               "predicted spread against the binomial floor, and settling time (or the herding an unstable loop "
               "falls into)");
  check->add_option("scenario", check_path, "Scenario file (YAML)")->required();
  check->add_flag("--json", check_json, "Print the analysis as JSON instead");

  TuneArgs tune_args;
  std::size_t settle = 0;
  CLI::App* tune = app.add_subcommand(
      "tune", "Design every suburb's controller from the linearised closed loop: feedforward pi* plus a lag "
              "controller whose gain gives the fastest settling within the stated spread and whose pole leaves at "
              "most the stated part of a model error in any direction; write the scenario again with only the "
              "controllers changed and the design in a comment");
  tune->add_option("scenario", tune_args.scenario, "Scenario file (YAML)")->required();
  tune->add_option("--out", tune_args.out, "The tuned scenario file to write")->required();
  tune->add_option("--spread", tune_args.goals.spread,
                   "Largest stationary error std allowed, in times the binomial floor (the spread of the best "
                   "constant incentive; no controller does better)")
      ->capture_default_str();
  tune->add_option("--settle", settle, "Settle (2 %) within this many steps if the spread allows; default: as fast "
                                       "as the spread allows")
      ->check(count_check(kSteps));
  tune->add_option("--type", tune_args.type, "lag (keeps Theorem 1's precondition) or pi (an integrator, pole at 1)")
      ->capture_default_str();
  tune->add_option("--steady-error", tune_args.steady_error_percent,
                   "lag: the largest part of a constant model error, in percent, the loop may leave at rest in any "
                   "direction (drivers leaving every suburb for the City as well as one suburb at a time); its "
                   "pole beta is chosen for it on the coupled loop")
      ->capture_default_str();
  tune->add_option("--model-error", tune_args.model_error_utility,
                   "The model error (utils in a location's utility, every class) whose effect the design comment "
                   "states, at a constant pi* and with the tuned loop")
      ->capture_default_str();
  tune->add_option("--identify", tune_args.identify_days,
                   "SUMO scenarios: measure the plant's sensitivity with this many probing days around pi* and "
                   "design from that (capacity limits and overflows make it differ from the logit's); at least "
                   "suburbs + 2, and suburbs + 4 leaves the fit the 3 spare days it needs to be trusted")
      ->check(count_check(kSteps));
  tune->add_option("--seed", tune_args.seed, "Seed of the probing run (default: the scenario's)")->check(count_check(kSeed));

  RunArgs ens, run, cmp;
  const auto add_run_options = [](CLI::App* sub, RunArgs& a, bool many_runs) {
    sub->add_option("scenario", a.scenario, "Scenario file (YAML)");
    sub->add_option("--out", a.out, "Output directory (created; refused if not empty, unless --overwrite)");
    sub->add_flag("--overwrite", a.overwrite, "Replace a non-empty --out wholly (its old files are removed first)");
    if (many_runs) sub->add_option("--runs", a.runs, "Number of runs R (default: the scenario's ensemble.runs)")->check(count_check(kRuns));
    // Two options, not one with two names, so that an error names the one the user typed.
    CLI::Option* steps = sub->add_option("--steps", a.steps,
                                         "Steps per run K (default: ensemble.steps; within-day SUMO: the periods of one "
                                         "day)")
                             ->check(count_check(kSteps));
    sub->add_option("--days", a.steps, "The same as --steps, for day-to-day SUMO scenarios (a step is a day)")
        ->check(count_check(kDays))
        ->excludes(steps);
    sub->add_option("--seed", a.seed, "Seed; run r draws from a generator derived from (seed, r)")->check(count_check(kSeed));
    if (many_runs) sub->add_option("--threads", a.threads, "Threads for abstract scenarios (default: all cores); "
                                                           "results do not depend on it")
                       ->check(count_check(kThreads));
    if (many_runs) sub->add_option("--workers", a.workers, "Worker processes for SUMO scenarios (default: all cores); "
                                                           "results do not depend on it")
                       ->check(count_check(kWorkers));
    sub->add_option("--resume", a.resume, "Continue the interrupted experiment in this directory (its "
                                          "checkpoint.json names scenario and settings); ends with the same "
                                          "results as an uninterrupted run");
    sub->add_flag("--quiet,-q", a.quiet, "No progress display");
    if (!many_runs || sub->get_name() == "ensemble")
      sub->add_option("--policy", a.policy, "The policy to follow: controlled (the suburbs' own controllers, the "
                                            "default), none, or one of the scenario's `policies:`");
    sub->add_flag("--gui", a.gui, "SUMO scenarios: run in sumo-gui through libtraci, to watch");
    sub->add_option("--connect", a.connect, "SUMO scenarios: attach to a running `sumo --remote-port P` at HOST:P")
        ->check(host_port_check());
    sub->add_option("--connect-timeout-s", a.connect_timeout_s,
                    "SUMO scenarios with --connect: the longest wait for one answer of that SUMO (s, default 30); "
                    "then the run fails as on a SUMO failure")
        ->check(positive_check(1e6));
    sub->add_option("--sumo-option", a.sumo_options, "SUMO scenarios: extra SUMO option words, passed through "
                                                      "(repeat: --sumo-option=--time-to-teleport --sumo-option=120)")
        ->allow_extra_args(false);
    sub->add_option("--max-day-wall-s", a.max_day_wall_s,
                    "SUMO scenarios: a day that takes longer than this (wall time, s) fails its run; finished runs "
                    "are kept")
        ->check(positive_check(1e6));
  };
  CLI::App* ensemble = app.add_subcommand("ensemble", "Run R independent runs of K steps (random initial conditions "
                                                      "per run); write per-step statistics across runs "
                                                      "(stats.csv, summary.json)");
  add_run_options(ensemble, ens, true);
  ensemble->add_flag("--sumo-outputs", ens.sumo_outputs, "SUMO scenarios: keep SUMO's outputs under DIR/sumo/");
  CLI::App* run_cmd = app.add_subcommand("run", "One run of a scenario (SUMO: one closed-loop simulation, SUMO's "
                                                "outputs kept under DIR/sumo/)");
  add_run_options(run_cmd, run, false);
  CLI::App* compare = app.add_subcommand("compare", "Run every policy of the scenario (no incentives, its controllers, "
                                                    "and those its policies: list) on common random numbers with its "
                                                    "events; rank them in comparison.md (and comparison.csv)");
  add_run_options(compare, cmp, true);
  compare->add_option("--policies", cmp.policies, "Policies to compare, besides none (default: all of the "
                                                  "scenario's: controlled and its `policies:`)")
      ->delimiter(',');
  compare->add_option("--from-step", cmp.from_step, "First step of the window the tables summarise (default: the "
                                                    "second half, or the first micro day after plant.meso_days)");
  CompareArgs cmp_stats;
  compare->add_option("--confidence", cmp_stats.confidence, "Confidence of every interval, and of --select-best's "
                                                            "guarantee")
      ->capture_default_str()
      ->check(confidence_check());
  compare->add_option("--precision", cmp_stats.precision,
                      "Run in rounds until every named interval (each policy's mean, and its difference against none) "
                      "has this half-width: 5% (of the mean; against none, of none's mean) or 0.5 (in the metric's "
                      "unit); --runs is the first round (default 10)");
  compare->add_option("--metrics", cmp_stats.metrics, "Metrics --precision applies to and comparison.md states runs "
                                                      "needed for (default: rms_error, the ranking metric; e.g. "
                                                      "cbd_vehicle_km,to_city)")
      ->delimiter(',');
  compare->add_option("--max-runs", cmp_stats.max_runs, "--precision or --select-best: the most runs of a policy "
                                                        "(default 200); reaching it is said")
      ->check(count_check(kRuns));
  compare->add_flag("--select-best", cmp_stats.select_best,
                    "Pick the best policy by Kim and Nelson's fully sequential procedure: runs one more of each "
                    "policy still in contention until one is left; best, or within --delta of the best, with "
                    "probability >= --confidence");
  compare->add_option("--delta", cmp_stats.delta, "--select-best's indifference zone: the smallest difference worth "
                                                  "telling, in the metric's unit")
      ->check(positive_check(1e12));
  compare->add_option("--metric", cmp_stats.metric, "--select-best's metric (default rms_error, the ranking metric; "
                                                    "smaller is better)");
  compare->add_flag("--larger-is-better", cmp_stats.larger_is_better, "--select-best: the largest mean is best "
                                                                      "(e.g. cbd_mean_speed_kmh)");
  compare->add_option("--first-runs", cmp_stats.first_runs, "--select-best's first stage: runs of every policy "
                                                            "before any is dropped (at least 2)")
      ->capture_default_str()
      ->check(count_check({2, kRuns.max, "runs"}));

  ProbabilityArgs prob;
  CLI::App* probabilities = app.add_subcommand(
      "probabilities", "Write each class's choice probabilities on a grid of the first two suburbs' incentives "
                       "(the paper's Fig. 3)");
  probabilities->add_option("scenario", prob.scenario, "Scenario file (YAML)")->required();
  probabilities->add_option("--out", prob.out, "Output CSV file")->required();
  probabilities->add_option("--max-incentive", prob.max_incentive, "Largest incentive on the grid")
      ->capture_default_str()
      ->check(positive_check(1e6));
  probabilities->add_option("--points", prob.points, "Grid points per incentive")
      ->capture_default_str()
      ->check(count_check(kPoints));

  DiagnoseArgs diagnose_args;
  const CLI::App* diagnose = add_diagnose_command(app, diagnose_args);
  GateArgs gate_args;
  const CLI::App* gate = add_gate_command(app, gate_args);
  const CLI::App* network = add_network_command(app);
  EstimateArgs estimate_args;
  const CLI::App* estimate = add_estimate_command(app, estimate_args);

  harden_options(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    throw InputError({Problem{"command line", 0, 0, "", e.what()}});
  }
  if (*check) return command_check(check_path, check_json);
  if (*tune) {
    if (tune->count("--settle")) tune_args.goals.settle_steps = settle;
    return command_tune(tune_args);
  }
  if (*ensemble) return command_ensemble(ens, false);
  if (*run_cmd) return command_ensemble(run, true);
  if (*compare) {
    cmp_stats.first_runs_given = compare->count("--first-runs") > 0;
    return command_compare(cmp, cmp_stats);
  }
  if (*diagnose) return command_diagnose(diagnose_args);
  if (*gate) return command_gate(gate_args);
  if (*network) return command_network(network->remaining());
  if (*estimate) return command_estimate(estimate_args);
  return command_probabilities(prob);
}

}  // namespace ergopark::app
