#include "app/output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace ergopark::app {

std::string stats_csv(const loop::SignalLayout& layout, const loop::StepStatistics& stats) {
  const auto& names = layout.names();
  // Reserved once for the longest line: growing by copies would touch every page several times.
  std::size_t longest_name = 0;
  for (const auto& name : names) longest_name = std::max(longest_name, name.size());
  std::string out;
  out.reserve(64 + stats.steps() * names.size() * (longest_name + 4 * 25 + 26));
  fmt::format_to(std::back_inserter(out), "step,signal,mean,std,min,max\n");
  for (std::size_t k = 0; k < stats.steps(); ++k)
    for (std::size_t s = 0; s < names.size(); ++s)
      fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{}\n", k, names[s], stats.mean(k, s), stats.stddev(k, s),
                     stats.min(k, s), stats.max(k, s));
  return out;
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
