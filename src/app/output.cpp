#include "app/output.hpp"

#include "io/atomic_write.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

namespace ergopark::app {

void format_stats_csv(const loop::SignalLayout& layout, const loop::StepStatistics& stats,
                      const std::function<void(std::string_view)>& sink) {
  constexpr std::size_t piece = 64 * 1024;
  fmt::basic_memory_buffer<char, piece + 1024> buffer;
  fmt::format_to(std::back_inserter(buffer), FMT_COMPILE("step,signal,mean,std,min,max\n"));
  const auto& names = layout.names();
  for (std::size_t k = 0; k < stats.steps(); ++k)
    for (std::size_t s = 0; s < names.size(); ++s) {
      fmt::format_to(std::back_inserter(buffer), FMT_COMPILE("{},{},{},{},{},{}\n"), k, names[s], stats.mean(k, s),
                     stats.stddev(k, s), stats.min(k, s), stats.max(k, s));
      if (buffer.size() >= piece) {
        sink({buffer.data(), buffer.size()});
        buffer.clear();
      }
    }
  if (buffer.size() > 0) sink({buffer.data(), buffer.size()});
}

std::string stats_csv(const loop::SignalLayout& layout, const loop::StepStatistics& stats) {
  std::string out;
  format_stats_csv(layout, stats, [&out](std::string_view piece) { out += piece; });
  return out;
}

void write_stats_csv(const std::filesystem::path& path, const loop::SignalLayout& layout,
                     const loop::StepStatistics& stats) {
  io::AtomicFile file(path);
  format_stats_csv(layout, stats, [&file](std::string_view piece) { file.write(piece); });
  file.commit();
}

void format_runs_csv(const std::vector<std::string>& columns, std::span<const RunRows> policies,
                     const std::function<void(std::string_view)>& sink) {
  constexpr std::size_t piece = 64 * 1024;
  fmt::basic_memory_buffer<char, piece + 1024> buffer;
  fmt::format_to(std::back_inserter(buffer), FMT_COMPILE("policy,run,signal,value\n"));
  for (const RunRows& p : policies) {
    if (p.stats->runs() > 0 && p.stats->run_columns() != columns.size())
      throw std::logic_error("runs.csv: the runs' rows do not have the window's columns");
    for (std::size_t i = 0; i < p.stats->runs(); ++i) {
      const std::span<const double> row = p.stats->run_means(i);
      for (std::size_t c = 0; c < columns.size(); ++c)
        fmt::format_to(std::back_inserter(buffer), FMT_COMPILE("{},{},{},{}\n"), p.policy, p.stats->first_run() + i,
                       columns[c], row[c]);
      if (buffer.size() >= piece) {
        sink({buffer.data(), buffer.size()});
        buffer.clear();
      }
    }
  }
  if (buffer.size() > 0) sink({buffer.data(), buffer.size()});
}

std::string runs_csv(const std::vector<std::string>& columns, std::span<const RunRows> policies) {
  std::string out;
  format_runs_csv(columns, policies, [&out](std::string_view piece) { out += piece; });
  return out;
}

void write_runs_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                    std::span<const RunRows> policies) {
  io::AtomicFile file(path);
  format_runs_csv(columns, policies, [&file](std::string_view piece) { file.write(piece); });
  file.commit();
}

std::vector<SignalSummary> summarise(const loop::SignalLayout& layout, const loop::StepStatistics& stats,
                                     std::optional<std::size_t> from_step) {
  std::vector<SignalSummary> summary;
  const std::size_t first = std::min(from_step.value_or(stats.steps() / 2), stats.steps() - 1);
  const double n = static_cast<double>(stats.steps() - first);
  for (std::size_t s = 0; s < layout.size(); ++s) {
    SignalSummary entry{layout.names()[s], 0.0, 0.0};
    for (std::size_t k = first; k < stats.steps(); ++k) {
      entry.mean += stats.mean(k, s);
      entry.std += stats.stddev(k, s);
    }
    entry.mean /= n;
    entry.std /= n;
    summary.push_back(entry);
  }
  return summary;
}

}  // namespace ergopark::app
