#include "app/commands.hpp"

#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "app/progress.hpp"
#include "choice/logit.hpp"
#include "loop/ensemble.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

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

[[noreturn]] void bad_argument(const std::string& option, const std::string& message) {
  throw InputError({Problem{"command line", 0, 0, option, message}});
}

std::size_t default_threads() { return std::max(1U, std::thread::hardware_concurrency()); }

struct EnsembleArgs {
  std::string scenario;
  std::string out;
  std::optional<std::size_t> runs, steps, threads;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
};

std::string format_poles(const control::StateSpace& system) {
  std::vector<std::string> poles;
  for (const std::complex<double>& p : system.poles())
    poles.push_back(p.imag() == 0.0 ? fmt::format("{:.6g}", p.real()) : fmt::format("{:.6g}{:+.6g}i", p.real(), p.imag()));
  return poles.empty() ? "none (static gain)" : fmt::format("{}", fmt::join(poles, ", "));
}

int command_check(const std::string& path) {
  const scenario::Scenario s = scenario::load_scenario(path);
  fmt::print("{}: scenario '{}' is valid: {} drivers in {} classes, {} suburbs and the city '{}'\n", path, s.name,
             s.num_drivers(), s.classes.size(), s.suburbs.size(), s.city);
  bool theorem = true;
  for (const auto& sub : s.suburbs) {
    const auto& c = sub.control.controller.system();
    const auto& f = sub.control.filter;
    fmt::print("  {}: reference {}\n", sub.name, sub.control.reference);
    fmt::print("    controller {}: poles {}; spectral radius {:.6g}: {}\n", sub.controller_type, format_poles(c),
               c.spectral_radius(), c.is_stable() ? "stable" : "NOT stable");
    fmt::print("    filter {}: poles {}; spectral radius {:.6g}: {}\n", sub.filter_type, format_poles(f),
               f.spectral_radius(), f.is_stable() ? "stable" : "NOT stable");
    for (const auto* block : {&c, &f}) {
      if (block->is_stable()) continue;
      theorem = false;
      const bool marginal = block->spectral_radius() <= 1.0 + 1e-12;
      spdlog::warn("suburb {}: the {} {} spectral radius {:.6g}{}", sub.name, block == &c ? "controller" : "filter",
                   marginal ? "is only marginally stable:" : "is unstable:", block->spectral_radius(),
                   marginal && sub.controller_type == "pi" && block == &c
                       ? " (a PI controller integrates the error; the paper prefers the lag controller)"
                       : "");
    }
  }
  fmt::print("Theorem 1 precondition (every controller and filter stable): {}\n",
             theorem ? "holds: the loop converges in distribution to a unique invariant measure"
                     : "does NOT hold: convergence to a unique invariant measure is not guaranteed");
  return 0;
}

nlohmann::json versions() {
  return {{"ergopark", kVersion},
          {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"compiler", __VERSION__}};
}

int command_ensemble(const EnsembleArgs& args) {
  const scenario::Scenario s = scenario::load_scenario(args.scenario);
  loop::EnsembleOptions options;
  options.runs = args.runs.value_or(s.ensemble.runs);
  options.steps = args.steps.value_or(s.ensemble.steps);
  options.seed = args.seed.value_or(s.ensemble.seed);
  options.threads = args.threads.value_or(default_threads());
  if (options.runs == 0) bad_argument("--runs", "expected at least 1 run, found 0");
  if (options.steps == 0) bad_argument("--steps", "expected at least 1 step, found 0");
  if (options.threads == 0) bad_argument("--threads", "expected at least 1 thread, found 0");

  const fs::path out(args.out);
  fs::create_directories(out);
  const loop::SignalLayout layout = s.signal_layout();
  const loop::FeedbackLoop loop = s.feedback_loop();
  spdlog::info("{}: {} runs x {} steps, {} drivers, seed {}, {} threads", s.name, options.runs, options.steps,
               s.num_drivers(), options.seed, options.threads);
  Progress progress("runs", options.runs, args.quiet);
  options.on_progress = [&progress](std::size_t done) { progress.update(done); };

  const auto start = std::chrono::steady_clock::now();
  const loop::StepStatistics stats = loop::run_ensemble(
      loop, [&s] { return std::make_unique<abstract::AbstractPlant>(s.classes); }, layout, options);
  const double simulated_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  write_atomically(out / "stats.csv", stats_csv(layout, stats));
  nlohmann::json signals = nlohmann::json::object();
  for (const SignalSummary& entry : summarise(layout, stats)) signals[entry.name] = {{"mean", entry.mean}, {"std", entry.std}};
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::json summary = {
      {"scenario", {{"name", s.name}, {"path", args.scenario}, {"text", s.source}}},
      {"seed", options.seed},
      {"runs", options.runs},
      {"steps", options.steps},
      {"threads", options.threads},
      {"summary_steps", {options.steps / 2, options.steps - 1}},
      {"signals", signals},
      {"versions", versions()},
      {"wall_time_s", {{"simulation", simulated_s}, {"total", wall_s}}}};
  write_atomically(out / "summary.json", summary.dump(2) + "\n");
  spdlog::info("{} runs in {:.3f} s; results in {} (stats.csv, summary.json)", options.runs, wall_s, out.string());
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
  if (args.points < 2) bad_argument("--points", fmt::format("expected at least 2 points, found {}", args.points));
  if (!(args.max_incentive > 0.0)) bad_argument("--max-incentive", fmt::format("expected > 0, found {}", args.max_incentive));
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
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  write_atomically(out, fmt::to_string(csv));
  spdlog::info("choice probabilities of {} classes on a {}-point grid written to {}", s.classes.size(), args.points,
               out.string());
  return 0;
}

}  // namespace

int run_cli(int argc, char** argv) {
  CLI::App app{"ergopark: feedback-controlled incentives that steer where commuters park.\n"
               "Each suburb's authority runs a stable controller on the filtered error between its reference\n"
               "and the realised occupancy; drivers choose by multinomial logit (see README.md)."};
  app.set_version_flag("--version", std::string("ergopark ") + kVersion);
  app.require_subcommand(1);
  app.footer("Examples:\n"
             "  ergopark check scenarios/paper.yaml\n"
             "  ergopark ensemble scenarios/paper.yaml --out out/paper\n"
             "  ergopark ensemble scenarios/paper.yaml --out out/quick --runs 100 --steps 200 --seed 7\n"
             "Exit codes: 0 success, 1 failure while running, 2 bad input (scenario or arguments).");

  std::string check_path;
  CLI::App* check = app.add_subcommand("check", "Validate a scenario; print each controller's and filter's poles and "
                                                "whether Theorem 1's stability precondition holds");
  check->add_option("scenario", check_path, "Scenario file (YAML)")->required();

  EnsembleArgs ens;
  CLI::App* ensemble = app.add_subcommand("ensemble", "Run R independent runs of K steps (random initial conditions "
                                                      "per run) and write per-step statistics across runs");
  ensemble->add_option("scenario", ens.scenario, "Scenario file (YAML)")->required();
  ensemble->add_option("--out", ens.out, "Output directory (created): stats.csv, summary.json")->required();
  ensemble->add_option("--runs", ens.runs, "Number of runs R (default: the scenario's ensemble.runs)");
  ensemble->add_option("--steps", ens.steps, "Steps per run K (default: the scenario's ensemble.steps)");
  ensemble->add_option("--seed", ens.seed, "Seed; run r draws from a generator derived from (seed, r)");
  ensemble->add_option("--threads", ens.threads, "Threads (default: all cores); results do not depend on it");
  ensemble->add_flag("--quiet,-q", ens.quiet, "No progress display");

  ProbabilityArgs prob;
  CLI::App* probabilities = app.add_subcommand(
      "probabilities", "Write each class's choice probabilities on a grid of the first two suburbs' incentives "
                       "(the paper's Fig. 3)");
  probabilities->add_option("scenario", prob.scenario, "Scenario file (YAML)")->required();
  probabilities->add_option("--out", prob.out, "Output CSV file")->required();
  probabilities->add_option("--max-incentive", prob.max_incentive, "Largest incentive on the grid")->capture_default_str();
  probabilities->add_option("--points", prob.points, "Grid points per incentive")->capture_default_str();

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
  if (*check) return command_check(check_path);
  if (*ensemble) return command_ensemble(ens);
  return command_probabilities(prob);
}

}  // namespace ergopark::app
