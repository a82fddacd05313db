#pragma once
// The data ergopark writes (each file through io/atomic_write.hpp: write_atomically, or AtomicFile in pieces).
#include "loop/signals.hpp"
#include "loop/step_statistics.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace ergopark::app {

// Long form: step,signal,mean,std,min,max; std is the sample standard deviation across runs.
// Formatted in pieces of about 64 KiB, each handed to `sink` in order: a string the size of the file
// would be fresh memory, and touching a fresh page costs more here than formatting into it.
void format_stats_csv(const loop::SignalLayout& layout, const loop::StepStatistics& stats,
                      const std::function<void(std::string_view)>& sink);
// The same as one string, and written to `path` through io::AtomicFile.
std::string stats_csv(const loop::SignalLayout& layout, const loop::StepStatistics& stats);
void write_stats_csv(const std::filesystem::path& path, const loop::SignalLayout& layout,
                     const loop::StepStatistics& stats);

// Long form: policy,run,signal,value, each run's means over the window (columns: loop::RunWindow's),
// every number exact (shortest round trip), so that any interval can be recomputed from it.
struct RunRows {
  std::string policy;
  const loop::StepStatistics* stats;
};
// In pieces of about 64 KiB (as stats.csv), as one string, or written to `path` through io::AtomicFile.
void format_runs_csv(const std::vector<std::string>& columns, std::span<const RunRows> policies,
                     const std::function<void(std::string_view)>& sink);
std::string runs_csv(const std::vector<std::string>& columns, std::span<const RunRows> policies);
void write_runs_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                    std::span<const RunRows> policies);

// Per signal: mean over runs and steps K/2..K-1 (or from_step..K-1) of the per-step means, and the
// per-step standard deviation across runs averaged over the same steps.
struct SignalSummary {
  std::string name;
  double mean = 0.0;
  double std = 0.0;
};
std::vector<SignalSummary> summarise(const loop::SignalLayout& layout, const loop::StepStatistics& stats,
                                     std::optional<std::size_t> from_step = std::nullopt);

}  // namespace ergopark::app
