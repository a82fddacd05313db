#include "app/experiment.hpp"

#include "abstract/abstract_plant.hpp"
#include "app/arguments.hpp"
#include "app/checkpoint.hpp"
#include "app/inputs.hpp"
#include "app/output.hpp"
#include "app/process.hpp"
#include "app/progress.hpp"
#include "app/results.hpp"
#include "loop/interrupt.hpp"
#include "loop/step_statistics.hpp"
#include "io/input_file.hpp"
#include "scenario/input_error.hpp"
#include "sumo/plant_factory.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <map>
#include <memory>
#include <stdexcept>


namespace ergopark::app {
namespace {

namespace fs = std::filesystem;






// The scenario's signals: a SUMO plant adds its congestion metrics.
loop::SignalLayout layout_of(const scenario::Scenario& s) {
  return s.signal_layout(s.plant_metrics());
}


loop::PlantFactory plant_factory(const scenario::Scenario& s, const RunSettings& settings, const fs::path& out) {
  if (!s.sumo) return [&s] { return std::make_unique<abstract::AbstractPlant>(s.classes, std::nullopt, s.events.classes); };
  sumo::SumoSettings sumo = *s.sumo;
  sumo.transport = settings.transport;
  sumo.max_day_wall_s = settings.max_day_wall_s;
  sumo.sumo_options.insert(sumo.sumo_options.end(), settings.sumo_options.begin(), settings.sumo_options.end());
  std::optional<fs::path> sumo_dir;
  if (settings.sumo_outputs) sumo_dir = out / "sumo";
  return [&s, sumo, sumo_dir] {
    return sumo::make_sumo_plant(sumo::PlantRequest{sumo, s.suburb_names(), s.city, s.classes, sumo_dir, s.events.classes, s.events.capacities});
  };
}





Outcome run_from(const scenario::Scenario& s, const std::string& scenario_path, RunSettings settings,
                 const fs::path& out, const std::string& policy, std::optional<loop::StepStatistics> resume,
                 std::size_t resume_batches) {
  const loop::SignalLayout layout = layout_of(s);
  const loop::FeedbackLoop loop = s.feedback_loop(policy);
  loop::EnsembleOptions options;
  static_cast<loop::EnsembleShape&>(options) = settings;
  options.runs_per_batch = runs_per_batch(s);
  // libsumo runs one simulation per process: SUMO runs go to worker processes, abstract ones to threads.
  if (!s.sumo) options.workers = 0;
  options.progress_every_step = s.sumo.has_value();
  options.resume = std::move(resume);
  options.resume_batches = resume_batches;
  if (writes_outputs()) fs::create_directories(out);
  std::optional<Trace> trace;
  if (settings.trace && writes_outputs()) trace.emplace(out / "trace.csv", layout);
  if (trace) options.on_row = [&trace](std::size_t run, std::size_t k, std::span<const double> row) {
    if (run == 0) trace->add(k, row);
  };

  // The checkpoint follows the merged runs, so a SIGKILL loses only the runs in progress. Abstract
  // batches finish many times a second: for them it is rewritten at most once a second, the first time a
  // second after the start (the paper's whole ensemble takes less: a checkpoint written at its first
  // batch was work on the merging thread that the finished run deletes).
  const nlohmann::json inputs = input_fingerprints(s, scenario_path);
  if (writes_outputs())
    options.on_merged = [&, last = std::chrono::steady_clock::now()](std::size_t merged,
                                                                    const loop::StepStatistics& stats) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (!s.sumo && now - last < std::chrono::seconds(1)) return;
      last = now;
      write_checkpoint(scenario_path, s, policy, settings, inputs, merged, stats, out);
    };

  const bool days = s.sumo && s.sumo->time_scale == sumo::TimeScale::day_to_day;
  spdlog::info("{}: {} x {}, {}, seed {}, {}", s.name, counted(settings.runs, "run", "runs"),
               days ? counted(settings.steps, "day", "days") : counted(settings.steps, "step", "steps"),
               counted(s.num_drivers(), "driver", "drivers"), settings.seed,
               on_mpi()  ? "over MPI ranks"
               : s.sumo ? fmt::format("{} SUMO worker processes", std::min(settings.workers, settings.runs))
                        : fmt::format("{} threads", settings.threads));
  if (s.sumo && s.sumo->meso_days > 0)
    spdlog::info("days 0..{} in meso (to settle), days {}..{} in micro (to measure)", s.sumo->meso_days - 1,
                 s.sumo->meso_days, settings.steps - 1);
  // A SUMO step (a day, or a period of one) takes seconds: each gets its line in a log.
  Progress progress(days ? "days" : "steps", settings.runs * settings.steps, settings.quiet || !writes_outputs(),
                    s.sumo.has_value());
  options.on_progress = [&progress](std::size_t done) { progress.update(done); };

  const auto start = std::chrono::steady_clock::now();
  loop::EnsembleResult result = run_anywhere(loop, plant_factory(s, settings, out), layout, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.finish();
  // Another rank's share: a failure or stop in it went to rank 0 in its messages; rank 0 writes what
  // finished and ends the job.
  if (!writes_outputs()) {
    if (result.error) wait_for_rank0_to_end_the_job();
    if (result.interrupted) throw loop::Interrupted();
    return Outcome{layout, std::move(result.stats)};
  }
  if (result.error) {
    // What finished is kept; if that fails too (a full disk), the failure that came first is the one
    // reported, not the write that followed it.
    try {
      if (result.runs_merged > 0) write_results(s, scenario_path, policy, settings, out, layout, result, wall_s);
      write_checkpoint(scenario_path, s, policy, settings, inputs, result.batches_merged, result.stats, out);
      spdlog::warn("{} of {} runs finished and are in {}", result.runs_merged, settings.runs, out.string());
    } catch (const std::exception& later) {
      spdlog::warn("after the failure below, keeping what finished failed too: {}", later.what());
    }
    std::rethrow_exception(result.error);
  }
  if (result.runs_merged > 0) write_results(s, scenario_path, policy, settings, out, layout, result, wall_s);
  if (result.complete) {
    if (settings.keep_checkpoint)
      write_checkpoint(scenario_path, s, policy, settings, inputs, result.batches_merged, result.stats, out);
    else fs::remove(out / "checkpoint.json");
    spdlog::info("{} runs in {:.3f} s; results in {} (stats.csv, runs.csv, summary.json{}{})", settings.runs, wall_s,
                 out.string(), settings.trace ? ", trace.csv" : "", settings.sumo_outputs && s.sumo ? ", sumo/" : "");
    return Outcome{layout, std::move(result.stats)};
  }
  write_checkpoint(scenario_path, s, policy, settings, inputs, result.batches_merged, result.stats, out);
  // A failure is not suggested a resume: runs are deterministic, so it would fail the same way (or
  // refuse inputs changed to fix it). Nor is `run`, whose one run a resume starts again (trace marks run).
  if (settings.trace) spdlog::warn("stopped; the finished steps of the run are in {}", (out / "trace.csv").string());
  else
    spdlog::warn("{} of {} runs finished and are in {}; continue with: {}", result.runs_merged, settings.runs,
                 out.string(), resume_command(settings, out));
  throw loop::Interrupted();
}

}  // namespace

std::size_t runs_per_batch(const scenario::Scenario& s) { return s.sumo ? 1 : loop::kRunsPerBatch; }

void plan_experiment(const scenario::Scenario& s, const std::string& scenario_path, const RunSettings& settings,
                     const fs::path& out, const std::string& policy) {
  fs::create_directories(out);
  write_checkpoint(scenario_path, s, policy, settings, input_fingerprints(s, scenario_path), 0,
                   loop::StepStatistics(settings.steps, layout_of(s).size()), out);
}

Outcome run_experiment(const scenario::Scenario& s, const std::string& scenario_path, RunSettings settings,
                       const fs::path& out, const std::string& policy) {
  return run_from(s, scenario_path, std::move(settings), out, policy, std::nullopt, 0);
}








namespace {

// The scenario's text without what `none` does not read: its policies and the suburbs' controllers.
std::string baseline_text(const std::string& text) {
  YAML::Node root = YAML::Load(text);
  root.remove("policies");
  if (YAML::Node suburbs = root["suburbs"]; suburbs.IsSequence())
    for (YAML::Node suburb : suburbs)
      if (suburb.IsMap()) suburb.remove("controller");
  YAML::Emitter e;
  e << root;
  return e.c_str();
}

// Every input's fingerprint but the scenario file's (its text is compared apart).
std::map<std::string, std::string> other_inputs(const nlohmann::json& inputs, const std::string& scenario_path) {
  auto files = inputs.get<std::map<std::string, std::string>>();
  files.erase(fs::absolute(scenario_path).lexically_normal().string());
  return files;
}

}  // namespace

std::optional<KeptOutcome> reusable_baseline(const fs::path& dir, const scenario::Scenario& s,
                                             const std::string& scenario_path, const RunSettings& settings) {
  std::string text;
  try {
    text = io::read_input(dir / kBaselineFile);
  } catch (const io::InputFileError&) {
    return std::nullopt;  // no baseline to reuse: run it
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  // Anything missing or of another type means a checkpoint that cannot vouch for itself: run again.
  try {
    loop::EnsembleOptions shape;
    shape.runs = settings.runs;
    shape.runs_per_batch = runs_per_batch(s);
    const nlohmann::json limit = settings.max_day_wall_s ? nlohmann::json(*settings.max_day_wall_s) : nlohmann::json();
    if (j.at("policy") != "none" || j.at("runs") != settings.runs || j.at("steps") != settings.steps ||
        j.at("seed") != settings.seed || j.at("window_from") != settings.window_from ||
        j.at("sumo_options") != settings.sumo_options || j.value("max_day_wall_s", nlohmann::json()) != limit ||
        j.at("batches_merged") != shape.batches())
      return std::nullopt;
    if (baseline_text(j.at("scenario_text").get<std::string>()) != baseline_text(s.source)) return std::nullopt;
    if (other_inputs(j.at("inputs"), j.at("scenario_path").get<std::string>()) !=
        other_inputs(input_fingerprints(s, scenario_path), scenario_path))
      return std::nullopt;
    const loop::SignalLayout layout = layout_of(s);
    loop::StepStatistics stats =
        loop::deserialise(settings.steps, layout.size(), j.at("statistics").get<std::vector<double>>());
    if (stats.runs() != settings.runs) return std::nullopt;
    double wall_s = 0.0;
    const nlohmann::json sj = nlohmann::json::parse(io::read_input(dir / "summary.json"), nullptr, false);
    if (!sj.is_discarded() && sj.contains("wall_time_s") && sj["wall_time_s"].is_number()) wall_s = sj["wall_time_s"];
    return KeptOutcome{Outcome{layout, std::move(stats)}, wall_s};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_kept(const KeptOutcome& kept, const scenario::Scenario& s, const std::string& scenario_path,
                const RunSettings& settings, const fs::path& out, const std::string& policy) {
  fs::create_directories(out);
  loop::EnsembleOptions shape;
  shape.runs = settings.runs;
  shape.runs_per_batch = runs_per_batch(s);
  loop::EnsembleResult result{kept.outcome.stats, shape.batches(), settings.runs, true, false, nullptr};
  write_results(s, scenario_path, policy, settings, out, kept.outcome.layout, result, kept.wall_s);
  write_checkpoint(scenario_path, s, policy, settings, input_fingerprints(s, scenario_path), shape.batches(),
                   kept.outcome.stats, out);
}

namespace {

// The checkpoint's statistics, which must be those of the `merged` runs its batches say: a table of the
// right shape, each step counting every merged run, no negative sum of squares.
loop::StepStatistics checkpoint_statistics(const std::vector<double>& flat, std::size_t steps, std::size_t signals,
                                           std::size_t merged, const fs::path& file) {
  const auto refuse = [&](const std::string& message) { refuse_checkpoint(file, "statistics", message); };
  loop::StepStatistics stats(steps, signals);
  try {
    stats.read_flat(flat);
  } catch (const std::invalid_argument&) {
    refuse(fmt::format("expected the table of {} steps x {} signals the checkpoint's settings describe, found {} numbers",
                       steps, signals, flat.size()));
  }
  for (std::size_t k = 0; k < steps; ++k)
    if (stats.count(k) != merged)
      refuse(fmt::format("step {} counts {} runs where batches_merged makes {}", k, stats.count(k), merged));
  if (stats.runs() != 0 && (stats.first_run() != 0 || stats.runs() != merged))
    refuse(fmt::format("holds the rows of runs {} to {} where batches_merged makes 0 to {}", stats.first_run(),
                       stats.first_run() + stats.runs(), merged));
  const loop::StepStatistics::Raw raw = stats.raw();
  for (std::size_t i = 0; i < raw.m2.size(); ++i)
    if (raw.m2[i] < 0.0)
      refuse(fmt::format("entry {} (step {}) has a negative sum of squares ({}): not the moments of runs", i, i / signals,
                         raw.m2[i]));
  return stats;
}

}  // namespace

Resumption read_checkpoint(std::string_view text, const fs::path& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    refuse_checkpoint(file, "", fmt::format("not a checkpoint ergopark wrote: not JSON at byte {}", e.byte));
  }
  if (!j.is_object()) refuse_checkpoint(file, "", "not a checkpoint ergopark wrote: expected a JSON object, found " + std::string(j.type_name()));
  // Inputs first: a changed network would otherwise fail later with a misleading message, or mix runs.
  const auto recorded = checkpoint_value<std::map<std::string, std::string>>(j, "inputs", "a map from input file to fingerprint", file);
  check_inputs_unchanged(recorded, file);
  const auto path = checkpoint_value<std::string>(j, "scenario_path", "a path", file);
  scenario::Scenario s =
      scenario::parse_scenario(checkpoint_value<std::string>(j, "scenario_text", "a scenario's text", file), path);
  check_inputs_complete(recorded, input_names(s, path), file);  // their contents were checked above
  if (fingerprint_of(s.source) != recorded.at(fs::absolute(path).lexically_normal().string()))
    refuse_checkpoint(file, "scenario_text", "differs from " + path + ", the scenario file it was read from");
  RunSettings settings;
  settings.runs = checkpoint_count(j, "runs", kRuns, file);
  settings.steps = checkpoint_count(j, "steps", kSteps, file);
  settings.seed = checkpoint_count(j, "seed", kSeed, file);
  settings.threads = checkpoint_count(j, "threads", kThreads, file);
  settings.workers = checkpoint_count(j, "workers", kWorkers, file);
  settings.window_from = checkpoint_count(j, "window_from", {0, settings.steps - 1, "steps"}, file);
  settings.sumo_outputs = checkpoint_value<bool>(j, "sumo_outputs", "true or false", file);
  settings.trace = checkpoint_value<bool>(j, "trace", "true or false", file);
  settings.sumo_options = checkpoint_value<std::vector<std::string>>(j, "sumo_options", "a list of words", file);
  check_sumo_options(file.string(), settings.sumo_options);
  // The interrupted run's transport is kept: a --gui run resumes in sumo-gui.
  const auto connect = checkpoint_value<std::string>(j, "connect", "HOST:PORT or \"\"", file);
  // Absent from checkpoints written before --connect-timeout-s: the default then.
  std::optional<double> connect_timeout_s;
  if (const nlohmann::json t = j.value("connect_timeout_s", nlohmann::json()); !t.is_null() && !connect.empty()) {
    if (!t.is_number() || !(t.get<double>() > 0.0 && t.get<double>() <= 1e6))
      refuse_checkpoint(file, "connect_timeout_s", "expected a number of seconds above 0 (at most 1e6), found " + t.dump());
    connect_timeout_s = t.get<double>();
  }
  settings.transport = transport_for(checkpoint_value<bool>(j, "gui", "true or false", file),
                                     connect.empty() ? std::nullopt : std::optional(connect), connect_timeout_s);
  // Absent from checkpoints written before the option existed: those runs had no limit.
  const nlohmann::json max_day_wall_s = j.value("max_day_wall_s", nlohmann::json());
  if (!max_day_wall_s.is_null()) {
    if (!max_day_wall_s.is_number() || !(max_day_wall_s.get<double>() > 0.0))
      refuse_checkpoint(file, "max_day_wall_s", "expected a number of seconds above 0 or null, found " + max_day_wall_s.dump());
    settings.max_day_wall_s = max_day_wall_s.get<double>();
  }
  settings.keep_checkpoint = checkpoint_value<bool>(j, "keep_checkpoint", "true or false", file);
  settings.resume_command = checkpoint_value<std::string>(j, "resume_command", "a command line", file);
  loop::EnsembleOptions shape;
  shape.runs = settings.runs;
  shape.runs_per_batch = runs_per_batch(s);
  const auto batches = checkpoint_count(j, "batches_merged", {0, shape.batches(), "batches"}, file);
  std::optional<loop::StepStatistics> stats;
  if (batches > 0)
    stats = checkpoint_statistics(checkpoint_value<std::vector<double>>(j, "statistics", "a list of numbers", file),
                                  settings.steps, layout_of(s).size(), std::min(batches * shape.runs_per_batch, shape.runs),
                                  file);
  const auto policy = checkpoint_value<std::string>(j, "policy", "a policy name", file);
  s.feedback_loop(policy);  // a policy the scenario does not have is the checkpoint's fault
  return Resumption{std::move(s), path, policy, std::move(settings), std::move(stats), batches};
}

Outcome resume_experiment(const fs::path& out, bool quiet, std::optional<std::size_t> runs) {
  const fs::path file = out / "checkpoint.json";
  Resumption r = read_checkpoint(
      scenario::read_input_file(file.string(), "no checkpoint to resume from (nothing was interrupted there?)"), file);
  r.settings.quiet = quiet;
  const std::size_t recorded_runs = r.settings.runs;
  if (runs && *runs != recorded_runs) {
    // More runs: the batches so far must be whole, or run numbers would shift.
    const std::size_t per_batch = runs_per_batch(r.scenario);
    if (*runs < recorded_runs || r.batches * per_batch < recorded_runs || recorded_runs % per_batch != 0)
      throw std::logic_error("extending " + out.string() + ": its runs so far are not whole batches, or more than asked");
    r.settings.runs = *runs;
    spdlog::info("{}: {} runs more, to {}", out.string(), *runs - recorded_runs, *runs);
  } else {
    spdlog::info("resuming {} after {} finished batches", out.string(), r.batches);
  }
  return run_from(r.scenario, r.scenario_path, r.settings, out, r.policy, std::move(r.stats), r.batches);
}

}  // namespace ergopark::app
