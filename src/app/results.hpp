#pragma once
// What an experiment leaves in its directory: stats.csv and summary.json when runs finish, and
// trace.csv (every step of run 0) as it goes.
#include "app/experiment.hpp"
#include "loop/ensemble.hpp"
#include "loop/signals.hpp"
#include "scenario/scenario.hpp"

#include <filesystem>
#include <span>
#include <string>

#include <fmt/format.h>

namespace ergopark::app {

// Rewrites DIR/trace.csv (step, then every signal) with each finished step of run 0.
class Trace {
 public:
  Trace(std::filesystem::path file, const loop::SignalLayout& layout);
  void add(std::size_t k, std::span<const double> row);

 private:
  std::filesystem::path file_;
  fmt::memory_buffer text_;
};

// DIR/stats.csv, DIR/runs.csv and DIR/summary.json (scenario, policy, settings, references over time, signal
// summaries, versions, wall time).
void write_results(const scenario::Scenario& s, const std::string& scenario_path, const std::string& policy,
                   const RunSettings& settings, const std::filesystem::path& out, const loop::SignalLayout& layout,
                   const loop::EnsembleResult& result, double wall_s);

}  // namespace ergopark::app
