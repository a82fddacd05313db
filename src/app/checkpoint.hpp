#pragma once
// DIR/checkpoint.json: what a stopped experiment needs to go on (scenario text and path, fingerprints
// of every input, policy, settings, transport, and the statistics merged so far, bit-exact), written
// atomically as batches merge so that even a SIGKILL loses only the runs in progress.
#include "app/experiment.hpp"
#include "loop/step_statistics.hpp"
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace ergopark::app {

// The command that continues the experiment in `out`.
std::string resume_command(const RunSettings& settings, const std::filesystem::path& out);

void write_checkpoint(const std::string& scenario_path, const scenario::Scenario& s, const std::string& policy,
                      const RunSettings& settings, const nlohmann::json& inputs, std::size_t batches_merged,
                      const loop::StepStatistics& stats, const std::filesystem::path& out);

}  // namespace ergopark::app
