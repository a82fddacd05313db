#include "app/experiment.hpp"

#include "abstract/abstract_plant.hpp"
#include "app/arguments.hpp"
#include "app/inputs.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "io/atomic_write.hpp"
#include "loop/interrupt.hpp"
#include "loop/step_statistics.hpp"
#include "scenario/input_error.hpp"
#include "sumo/plant_factory.hpp"
#include "sumo/step_totals.hpp"

#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <memory>

#ifdef ERGOPARK_WITH_MPI
#include "mpi/mpi_ensemble.hpp"
#endif

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVersion = ERGOPARK_VERSION;

#ifdef ERGOPARK_WITH_MPI
std::unique_ptr<mpi::Session> mpi_session;
#endif

bool on_mpi() {
#ifdef ERGOPARK_WITH_MPI
  return mpi_session && mpi_session->size() > 1;
#else
  return false;
#endif
}

loop::EnsembleResult run_anywhere(const loop::FeedbackLoop& loop, const loop::PlantFactory& make_plant,
                                  const loop::SignalLayout& layout, const loop::EnsembleOptions& options) {
#ifdef ERGOPARK_WITH_MPI
  if (on_mpi()) {
    loop::EnsembleOptions one = options;
    one.workers = 0;  // a rank is already a process of its own
    one.threads = 1;
    return mpi::run_ensemble(*mpi_session, loop, make_plant, layout, one);
  }
#endif
  return loop::run_ensemble_until_stopped(loop, make_plant, layout, options);
}

// A repeated signal only repeats the request: restoring the default action would let a second Ctrl-C
// end the process while it writes what finished (SIGKILL still ends it, and the checkpoint written as
// batches merge keeps their results).
void on_signal(int) { loop::request_stop(); }

nlohmann::json versions() {
  return {{"ergopark", kVersion},
          {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"compiler", __VERSION__}};
}

// The scenario's signals: a SUMO plant adds its congestion metrics.
loop::SignalLayout layout_of(const scenario::Scenario& s) {
  return s.signal_layout(s.sumo ? sumo::metric_names() : std::vector<std::string>{});
}

// A SUMO run is long: one run per batch, so a stop loses at most the runs in progress.
std::size_t runs_per_batch(const scenario::Scenario& s) { return s.sumo ? 1 : loop::kRunsPerBatch; }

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

// Rewrites DIR/trace.csv (step, then every signal) with each finished step of run 0.
class Trace {
 public:
  Trace(fs::path file, const loop::SignalLayout& layout) : file_(std::move(file)) {
    fmt::format_to(std::back_inserter(text_), "step");
    for (const auto& name : layout.names()) fmt::format_to(std::back_inserter(text_), ",{}", name);
    fmt::format_to(std::back_inserter(text_), "\n");
  }
  void add(std::size_t k, std::span<const double> row) {
    fmt::format_to(std::back_inserter(text_), "{}", k);
    for (double v : row) fmt::format_to(std::back_inserter(text_), ",{}", v);
    fmt::format_to(std::back_inserter(text_), "\n");
    io::write_atomically(file_, std::string_view(text_.data(), text_.size()));
  }

 private:
  fs::path file_;
  fmt::memory_buffer text_;
};

void write_results(const scenario::Scenario& s, const std::string& scenario_path, const std::string& policy,
                   const RunSettings& settings, const fs::path& out, const loop::SignalLayout& layout,
                   const loop::EnsembleResult& result, double wall_s) {
  io::write_atomically(out / "stats.csv", stats_csv(layout, result.stats));
  // Each location's reference as [[step, value], ...], one pair per change (events, profiles).
  nlohmann::json references = nlohmann::json::object();
  const loop::FeedbackLoop loop = s.feedback_loop();
  std::vector<std::size_t> steps{0};
  for (const auto& change : s.events.references) steps.push_back(change.step);
  const auto add = [&](const std::string& name, const auto& value_at) {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k : steps)
      if (list.empty() || list.back()[1] != value_at(k)) list.push_back({k, value_at(k)});
    references[name] = list;
  };
  for (std::size_t j = 0; j < s.suburbs.size(); ++j)
    add(s.suburbs[j].name, [&](std::size_t k) { return loop.references_at(k)[j]; });
  if (s.city_control.reference) add(s.city, [&](std::size_t k) { return loop.city_reference_at(k); });
  nlohmann::json signals = nlohmann::json::object();
  for (const SignalSummary& e : summarise(layout, result.stats)) signals[e.name] = {{"mean", e.mean}, {"std", e.std}};
  const nlohmann::json summary = {{"scenario", {{"name", s.name}, {"path", scenario_path}, {"text", s.source}}},
                                  {"plant", s.sumo ? "sumo" : "abstract"},
                                  {"policy", policy},
                                  {"event_steps", s.events.steps},
                                  {"complete", result.complete},
                                  {"seed", settings.seed},
                                  {"runs", result.runs_merged},
                                  {"runs_requested", settings.runs},
                                  {"steps", settings.steps},
                                  {"summary_steps", {settings.steps / 2, settings.steps - 1}},
                                  {"references", references},
                                  {"signals", signals},
                                  {"versions", versions()},
                                  {"wall_time_s", wall_s}};
  io::write_atomically(out / "summary.json", summary.dump(2) + "\n");
}

std::string resume_command(const RunSettings& settings, const fs::path& out) {
  return settings.resume_command.empty() ? "ergopark ensemble --resume " + out.string() : settings.resume_command;
}

void write_checkpoint(const std::string& scenario_path, const scenario::Scenario& s, const std::string& policy,
                      const RunSettings& settings, const nlohmann::json& inputs, std::size_t batches_merged,
                      const loop::StepStatistics& stats, const fs::path& out) {
  nlohmann::json j = {{"about", "ergopark checkpoint: continue with `" + resume_command(settings, out) + "`"},
                      {"keep_checkpoint", settings.keep_checkpoint},
                      {"resume_command", settings.resume_command},
                      {"scenario_path", fs::absolute(scenario_path).lexically_normal().string()},
                      {"inputs", inputs},
                      {"gui", settings.transport.binary == "sumo-gui"},
                      {"connect", settings.transport.connect.value_or("")},  // "": none
                      {"scenario_text", s.source},
                      {"policy", policy},
                      {"runs", settings.runs},
                      {"steps", settings.steps},
                      {"seed", settings.seed},
                      {"threads", settings.threads},
                      {"workers", settings.workers},
                      {"sumo_outputs", settings.sumo_outputs},
                      {"trace", settings.trace},
                      {"sumo_options", settings.sumo_options},
                      {"max_day_wall_s", settings.max_day_wall_s ? nlohmann::json(*settings.max_day_wall_s) : nlohmann::json()},
                      {"batches_merged", batches_merged}};
  // Merged statistics, bit-exact (JSON numbers round-trip doubles); none before the first batch.
  if (batches_merged > 0) j["statistics"] = loop::serialise(stats);
  io::write_atomically(out / "checkpoint.json", j.dump() + "\n");
}

Outcome run_from(const scenario::Scenario& s, const std::string& scenario_path, RunSettings settings,
                 const fs::path& out, const std::string& policy, std::optional<loop::StepStatistics> resume,
                 std::size_t resume_batches) {
  const loop::SignalLayout layout = layout_of(s);
  const loop::FeedbackLoop loop = s.feedback_loop(policy);
  loop::EnsembleOptions options;
  options.runs = settings.runs;
  options.steps = settings.steps;
  options.seed = settings.seed;
  options.threads = settings.threads;
  options.runs_per_batch = runs_per_batch(s);
  if (s.sumo) {
    // libsumo runs one simulation per process: SUMO runs go to worker processes.
    options.workers = settings.workers;
    options.progress_every_step = true;
  }
  options.resume = std::move(resume);
  options.resume_batches = resume_batches;
  if (writes_outputs()) fs::create_directories(out);
  std::optional<Trace> trace;
  if (settings.trace && writes_outputs()) trace.emplace(out / "trace.csv", layout);
  if (trace) options.on_row = [&trace](std::size_t run, std::size_t k, std::span<const double> row) {
    if (run == 0) trace->add(k, row);
  };

  // The checkpoint follows the merged runs, so a SIGKILL loses only the runs in progress. Abstract
  // batches finish many times a second: for them it is rewritten at most once a second.
  const nlohmann::json inputs = input_fingerprints(s, scenario_path);
  if (writes_outputs())
    options.on_merged = [&, last = std::chrono::steady_clock::time_point{}](std::size_t merged,
                                                                           const loop::StepStatistics& stats) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (!s.sumo && now - last < std::chrono::seconds(1)) return;
      last = now;
      write_checkpoint(scenario_path, s, policy, settings, inputs, merged, stats, out);
    };

  const bool days = s.sumo && s.sumo->time_scale == sumo::TimeScale::day_to_day;
  spdlog::info("{}: {} runs x {} {}, {} drivers, seed {}, {}", s.name, settings.runs, settings.steps,
               days ? "days" : "steps", s.num_drivers(), settings.seed,
               on_mpi()  ? "over MPI ranks"
               : s.sumo ? fmt::format("{} SUMO worker processes", std::min(settings.workers, settings.runs))
                        : fmt::format("{} threads", settings.threads));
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
#ifdef ERGOPARK_WITH_MPI
    if (result.error) mpi_session->wait_to_be_ended();
#endif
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
    spdlog::info("{} runs in {:.3f} s; results in {} (stats.csv, summary.json{}{})", settings.runs, wall_s,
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

Outcome resume_experiment(const fs::path& out, bool quiet) {
  const fs::path file = out / "checkpoint.json";
  std::ifstream in(file);
  if (!in)
    throw scenario::InputError({scenario::Problem{file.string(), 0, 0, "", "no checkpoint to resume from (nothing was interrupted there?)"}});
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw scenario::InputError({scenario::Problem{file.string(), 0, 0, "", std::string("not a valid checkpoint: ") + e.what()}});
  }
  // Inputs first: a changed network would otherwise fail later with a misleading message, or mix runs.
  check_inputs_unchanged(
      checkpoint_value<std::map<std::string, std::string>>(j, "inputs", "a map from input file to fingerprint", file), file);
  const auto path = checkpoint_value<std::string>(j, "scenario_path", "a path", file);
  const scenario::Scenario s =
      scenario::parse_scenario(checkpoint_value<std::string>(j, "scenario_text", "a scenario's text", file), path);
  RunSettings settings;
  settings.runs = checkpoint_count(j, "runs", kRuns, file);
  settings.steps = checkpoint_count(j, "steps", kSteps, file);
  settings.seed = checkpoint_count(j, "seed", kSeed, file);
  settings.threads = checkpoint_count(j, "threads", kThreads, file);
  settings.workers = checkpoint_count(j, "workers", kWorkers, file);
  settings.sumo_outputs = checkpoint_value<bool>(j, "sumo_outputs", "true or false", file);
  settings.trace = checkpoint_value<bool>(j, "trace", "true or false", file);
  settings.sumo_options = checkpoint_value<std::vector<std::string>>(j, "sumo_options", "a list of words", file);
  check_sumo_options(file.string(), settings.sumo_options);
  // The interrupted run's transport is kept: a --gui run resumes in sumo-gui.
  const auto connect = checkpoint_value<std::string>(j, "connect", "HOST:PORT or \"\"", file);
  settings.transport = transport_for(checkpoint_value<bool>(j, "gui", "true or false", file),
                                     connect.empty() ? std::nullopt : std::optional(connect));
  // Absent from checkpoints written before the option existed: those runs had no limit.
  const nlohmann::json max_day_wall_s = j.value("max_day_wall_s", nlohmann::json());
  if (!max_day_wall_s.is_null()) {
    if (!max_day_wall_s.is_number() || !(max_day_wall_s.get<double>() > 0.0))
      refuse_checkpoint(file, "max_day_wall_s", "expected a number of seconds above 0 or null, found " + max_day_wall_s.dump());
    settings.max_day_wall_s = max_day_wall_s.get<double>();
  }
  settings.keep_checkpoint = checkpoint_value<bool>(j, "keep_checkpoint", "true or false", file);
  settings.resume_command = checkpoint_value<std::string>(j, "resume_command", "a command line", file);
  settings.quiet = quiet;
  loop::EnsembleOptions shape;
  shape.runs = settings.runs;
  shape.runs_per_batch = runs_per_batch(s);
  const auto batches = checkpoint_count(j, "batches_merged", {0, shape.batches(), "batches"}, file);
  std::optional<loop::StepStatistics> stats;
  const std::size_t signals = layout_of(s).size();
  if (batches > 0)
    stats = loop::deserialise(settings.steps, signals,
                              checkpoint_value<std::vector<double>>(j, "statistics", "a list of numbers", file));
  spdlog::info("resuming {} after {} finished batches", out.string(), batches);
  const auto policy = checkpoint_value<std::string>(j, "policy", "a policy name", file);
  s.feedback_loop(policy);  // a policy the scenario does not have is the checkpoint's fault
  return run_from(s, path, settings, out, policy, std::move(stats), batches);
}

void use_mpi_if_launched([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef ERGOPARK_WITH_MPI
  if (!mpi::launched_by_mpi()) return;
  mpi_session = std::make_unique<mpi::Session>(argc, argv);
  if (mpi_session->rank() != 0) spdlog::set_level(spdlog::level::off);
#endif
}

int exit_code(int code) {
#ifdef ERGOPARK_WITH_MPI
  // Other ranks may be waiting on this one: a failure ends them all, and so does a stop that left one
  // running. Bad input (2) is the same on every rank, and each returns by itself.
  if (on_mpi() && (code == 1 || (code == 130 && mpi_session->unfinished()))) mpi_session->abort(code);
#endif
  return code;
}

std::string error_prefix() {
#ifdef ERGOPARK_WITH_MPI
  if (on_mpi() && mpi_session->rank() != 0) return fmt::format("MPI rank {}: ", mpi_session->rank());
#endif
  return "";
}

bool writes_outputs() {
#ifdef ERGOPARK_WITH_MPI
  return !mpi_session || mpi_session->rank() == 0;
#else
  return true;
#endif
}

void log_to_stderr() {
  spdlog::set_default_logger(spdlog::stderr_color_mt("ergopark"));
  spdlog::set_pattern("[%H:%M:%S] [%^%l%$] %v");
}

void install_stop_handlers() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

}  // namespace ergopark::app
