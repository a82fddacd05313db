#include "app/checkpoint.hpp"

#include "io/atomic_write.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ergopark::app {

namespace fs = std::filesystem;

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
                      {"connect_timeout_s", settings.transport.connect_timeout_s},
                      {"scenario_text", s.source},
                      {"policy", policy},
                      {"runs", settings.runs},
                      {"steps", settings.steps},
                      {"seed", settings.seed},
                      {"threads", settings.threads},
                      {"workers", settings.workers},
                      {"window_from", settings.window_from},
                      {"sumo_outputs", settings.sumo_outputs},
                      {"trace", settings.trace},
                      {"sumo_options", settings.sumo_options},
                      {"max_day_wall_s", settings.max_day_wall_s ? nlohmann::json(*settings.max_day_wall_s) : nlohmann::json()},
                      {"batches_merged", batches_merged}};
  std::string text = j.dump();
  // Merged statistics, bit-exact (shortest round-trip numbers); none before the first batch. They are
  // most of the file, so they are formatted straight into its text: built as JSON values first, they
  // took a tenth of a short abstract ensemble's time, on the thread that merges.
  if (batches_merged > 0) {
    text.pop_back();  // the closing brace
    fmt::memory_buffer numbers;
    fmt::format_to(std::back_inserter(numbers), ",\"statistics\":[");
    const std::vector<double> flat = loop::serialise(stats);
    for (std::size_t i = 0; i < flat.size(); ++i) {
      if (i > 0) numbers.push_back(',');
      // JSON has no NaN or infinity: null, as nlohmann writes them (a resume then refuses the checkpoint).
      if (std::isfinite(flat[i])) fmt::format_to(std::back_inserter(numbers), "{}", flat[i]);
      else fmt::format_to(std::back_inserter(numbers), "null");
    }
    text.append(numbers.data(), numbers.size());
    text += "]}";
  }
  io::write_atomically(out / "checkpoint.json", text + "\n");
}

}  // namespace ergopark::app
