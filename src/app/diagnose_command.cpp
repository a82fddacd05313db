#include "app/diagnose_command.hpp"

#include "analysis/diagnose.hpp"
#include "app/arguments.hpp"
#include "app/output_paths.hpp"
#include "app/process.hpp"
#include "app/progress.hpp"
#include "io/atomic_write.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;
// Ordered: diagnose.json lists the settings and the verdict before the long per-step series.
using json = nlohmann::ordered_json;

analysis::DiagnoseSettings settings_for(const scenario::Scenario& s, const DiagnoseArgs& args) {
  analysis::DiagnoseSettings r;
  r.runs = args.runs.value_or(kDefaultRuns);
  r.steps = args.steps.value_or(kDefaultSteps);
  r.long_steps = args.long_steps.value_or(kDefaultLongSteps);
  r.threads = args.threads.value_or(default_threads());
  r.seed = args.seed.value_or(s.ensemble.seed);
  if (r.runs < 2) bad_argument("--runs", fmt::format("expected at least 2 runs, found {}", r.runs));
  if (r.steps < 2) bad_argument("--steps", fmt::format("expected at least 2 steps, found {}", r.steps));
  if (r.long_steps < r.steps + analysis::kMinSteadySteps)
    bad_argument("--long-steps", fmt::format("expected at least --steps + {} = {} (the first --steps steps are "
                                             "burn-in), found {}",
                                             analysis::kMinSteadySteps, r.steps + analysis::kMinSteadySteps,
                                             r.long_steps));
  if (r.threads == 0) bad_argument("--threads", "expected at least 1 thread, found 0");
  return r;
}

void print_summary(const scenario::Scenario& s, const analysis::DiagnoseSettings& settings, const json& d) {
  fmt::print("{}: {} runs x {} steps from each of {} initial distributions, one run of {} steps (seed {})\n", s.name,
             settings.runs, settings.steps, d["initial_distributions"].size(), settings.long_steps, settings.seed);
  std::vector<std::string> steps;
  for (const auto& e : d["initial_distributions"])
    if (e.contains("mixing_step"))
      steps.push_back(fmt::format("{} {}", e["name"].get<std::string>(),
                                  e["mixing_step"].is_null() ? "never"
                                                             : std::to_string(e["mixing_step"].get<std::size_t>())));
  fmt::print("  distance to the random start at its noise level (<= {:.3g} drivers) from step: {}\n",
             d["noise"]["threshold"].get<double>(), fmt::join(steps, ", "));
  const json& v = d["verdict"];
  fmt::print("  ensemble vs time averages: {} (largest difference {:.1f} SE, {})\n",
             v["averages_agree"].get<bool>() ? "agree" : "DIFFER", v["largest_average_difference_in_se"].get<double>(),
             v["largest_average_difference_signal"].get<std::string>());
  for (const auto& sub : s.suburbs) {
    const json& a = d["averages"]["occupancy." + sub.name];
    const json& sp = v["spread"][sub.name];
    fmt::print("  {}: mean occupancy {:.2f} +- {:.3f} over time, {:.2f} +- {:.3f} over runs (reference {:g}); "
               "stationary std {:.2f}, binomial floor {:.2f}: {:.1f}x\n",
               sub.name, a["time"]["mean"].get<double>(), a["time"]["se"].get<double>(),
               a["ensemble"]["mean"].get<double>(), a["ensemble"]["se"].get<double>(), sub.control.reference,
               sp["std"].get<double>(), sp["binomial_floor"].get<double>(), sp["ratio"].get<double>());
  }
  std::vector<std::string> memory;
  for (const auto& [name, m] : d["mixing"]["autocorrelation_memory"].items())
    memory.push_back(fmt::format("{} {} (tau_int {:.2f})", name.substr(std::string("occupancy.").size()),
                                 m.get<std::size_t>(), d["mixing"]["integrated_autocorrelation_time"][name].get<double>()));
  fmt::print("  autocorrelation memory of the occupancies, steps: {}\n", fmt::join(memory, ", "));
  fmt::print("verdict: {}\n", v["text"].get<std::string>());
}

}  // namespace

CLI::App* add_diagnose_command(CLI::App& app, DiagnoseArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "diagnose", "Theorem 1's ergodicity, measured: ensembles from several initial distributions and one long run; "
                  "write diagnose.json and print whether the loop converges and how its stationary spread compares "
                  "with the drivers' binomial noise (herding or good)");
  sub->add_option("scenario", args.scenario, "Scenario file (YAML; abstract plant)")->required();
  sub->add_option("--out", args.out, "Output directory (created): diagnose.json")->required();
  sub->add_option("--runs", args.runs, fmt::format("Runs per initial distribution R (default {})", kDefaultRuns));
  sub->add_option("--steps", args.steps, fmt::format("Steps per run K (default {})", kDefaultSteps));
  sub->add_option("--long-steps", args.long_steps,
                  fmt::format("Steps of the long run L; the first K are burn-in (default {})", kDefaultLongSteps));
  sub->add_option("--seed", args.seed, "Seed (default: the scenario's ensemble.seed)");
  sub->add_option("--threads", args.threads, "Threads (default: all cores); results do not depend on it");
  sub->add_flag("--quiet,-q", args.quiet, "No progress display");
  return sub;
}

int command_diagnose(const DiagnoseArgs& args) {
  const scenario::Scenario s = scenario::load_scenario(args.scenario);
  if (s.sumo)
    throw scenario::InputError({scenario::Problem{
        args.scenario, 0, 0, "plant.type",
        "diagnose needs an abstract plant: its ensembles take hundreds of thousands of plant steps and a SUMO step "
        "is a simulated day (use `ergopark ensemble` for SUMO scenarios)"}});
  if (!s.events.empty())
    throw scenario::InputError({scenario::Problem{
        args.scenario, 0, 0, "events",
        "diagnose needs a loop that stays the same over time (events change the classes or references from "
        "a step on, so there is no stationary distribution to find)"}});
  const analysis::DiagnoseSettings settings = settings_for(s, args);
  const fs::path out(args.out);
  if (fs::exists(out) && !fs::is_directory(out)) bad_argument("--out", out.string() + ": exists and is not a directory");
  check_output_file(out / "diagnose.json", {args.scenario}, "--out");

  spdlog::info("{}: diagnosing with {} runs x {} steps per initial distribution and a run of {} steps, seed {}, "
               "{} threads",
               s.name, settings.runs, settings.steps, settings.long_steps, settings.seed, settings.threads);
  const auto start = std::chrono::steady_clock::now();
  Progress progress("steps", analysis::diagnose_steps(s, settings), args.quiet);
  json diagnosis = analysis::diagnose(s, settings, [&progress](std::size_t done) { progress.update(done); });
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  json references = json::object();
  for (const auto& sub : s.suburbs) references[sub.name] = sub.control.reference;
  // No wall time or thread count: the file must be identical for any number of threads.
  json file = {{"scenario", {{"name", s.name}, {"path", args.scenario}, {"text", s.source}}},
               {"seed", settings.seed},
               {"runs", settings.runs},
               {"steps", settings.steps},
               {"late_window", {settings.late_from(), settings.steps - 1}},
               {"long_steps", settings.long_steps},
               {"burn_in", settings.burn_in()},
               {"locations", s.signal_layout().locations()},
               {"references", references},
               {"distance_window", analysis::kDistanceWindowSteps},
               {"noise_splits", analysis::kNoiseSplits},
               {"quantiles", analysis::kQuantiles}};
  file.update(diagnosis);
  if (!writes_outputs()) return 0;
  fs::create_directories(out);
  io::write_atomically(out / "diagnose.json", file.dump(1) + "\n");
  print_summary(s, settings, file);
  spdlog::info("diagnosis in {:.2f} s; results in {}", wall_s, (out / "diagnose.json").string());
  return 0;
}

}  // namespace ergopark::app
