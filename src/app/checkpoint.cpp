#include "app/checkpoint.hpp"

#include "io/atomic_write.hpp"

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

}  // namespace ergopark::app
