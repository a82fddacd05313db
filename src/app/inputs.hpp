#pragma once
// What an experiment read, fingerprinted, so that a resume can refuse inputs that changed since the
// interrupted run: the scenario file, and for SUMO scenarios every file of the network folder plus
// every file its layout.json names elsewhere (the bundled networks' vtypes.add.xml beside it). The fingerprint is 64-bit FNV-1a over the file's bytes (hex): enough to
// notice an edit, not a defence against forgery.
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>

namespace ergopark::app {

// {absolute path: fingerprint} of every input of s, read from scenario_file.
nlohmann::json input_fingerprints(const scenario::Scenario& s, const std::filesystem::path& scenario_file);

// Exit 2 naming each input recorded (by input_fingerprints) in `checkpoint` that is now missing or
// different.
void check_inputs_unchanged(const std::map<std::string, std::string>& recorded, const std::filesystem::path& checkpoint);

}  // namespace ergopark::app
