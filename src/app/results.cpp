#include "app/results.hpp"

#include "analysis/comparison.hpp"
#include "app/output.hpp"
#include "io/atomic_write.hpp"
#include "loop/run_window.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kVersion = ERGOPARK_VERSION;

nlohmann::json versions() {
  return {{"ergopark", kVersion},
          {"eigen", fmt::format("{}.{}.{}", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
          {"compiler", __VERSION__}};
}

}  // namespace

Trace::Trace(fs::path file, const loop::SignalLayout& layout) : file_(std::move(file)) {
  fmt::format_to(std::back_inserter(text_), "step");
  for (const auto& name : layout.names()) fmt::format_to(std::back_inserter(text_), ",{}", name);
  fmt::format_to(std::back_inserter(text_), "\n");
}

void Trace::add(std::size_t k, std::span<const double> row) {
  fmt::format_to(std::back_inserter(text_), "{}", k);
  for (double v : row) fmt::format_to(std::back_inserter(text_), ",{}", v);
  fmt::format_to(std::back_inserter(text_), "\n");
  io::write_atomically(file_, std::string_view(text_.data(), text_.size()));
}

void write_results(const scenario::Scenario& s, const std::string& scenario_path, const std::string& policy,
                   const RunSettings& settings, const fs::path& out, const loop::SignalLayout& layout,
                   const loop::EnsembleResult& result, double wall_s) {
  write_stats_csv(out / "stats.csv", layout, result.stats);
  const RunRows rows{policy, &result.stats};
  write_runs_csv(out / "runs.csv", analysis::run_columns(s, layout), {&rows, 1});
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
  for (const SignalSummary& e : summarise(layout, result.stats, settings.window_from)) signals[e.name] = {{"mean", e.mean}, {"std", e.std}};
  nlohmann::json summary = {{"scenario", {{"name", s.name}, {"path", scenario_path}, {"text", s.source}}},
                                  {"plant", s.sumo ? "sumo" : "abstract"},
                                  {"policy", policy},
                                  {"event_steps", s.events.steps},
                                  {"complete", result.complete},
                                  {"seed", settings.seed},
                                  {"runs", result.runs_merged},
                                  {"runs_requested", settings.runs},
                                  {"steps", settings.steps},
                                  {"summary_steps", {settings.window_from, settings.steps - 1}},
                                  {"references", references},
                                  {"signals", signals},
                                  {"versions", versions()},
                                  {"wall_time_s", wall_s}};
  if (s.sumo && s.sumo->meso_days > 0)  // which days ran in which model
    summary["day_models"] = {{{"model", "meso"}, {"days", {0, s.sumo->meso_days - 1}}},
                             {{"model", "micro"}, {"days", {s.sumo->meso_days, settings.steps - 1}}}};
  io::write_atomically(out / "summary.json", summary.dump(2) + "\n");
}

}  // namespace ergopark::app
