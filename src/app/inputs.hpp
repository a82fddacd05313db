#pragma once
// What an experiment read, fingerprinted, so that a resume can refuse inputs that changed since the
// interrupted run: the scenario file, and for SUMO scenarios every file of the network folder plus
// every file its layout.json names elsewhere (the bundled networks' vtypes.add.xml beside it). The fingerprint is 64-bit FNV-1a over the file's bytes (hex): enough to
// notice an edit, not a defence against forgery.
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::app {

// Every file an experiment on s reads: scenario_file first, then its network folder and the files in
// it and those its layout names (none for an abstract scenario).
std::vector<std::filesystem::path> input_files(const scenario::Scenario& s, const std::filesystem::path& scenario_file);

// 64-bit FNV-1a of the bytes, as 16 hex digits.
std::string fingerprint_of(std::string_view bytes);

// The absolute, normalised names of the files among input_files (the keys of input_fingerprints).
std::set<std::string> input_names(const scenario::Scenario& s, const std::filesystem::path& scenario_file);

// {absolute path: fingerprint} of every input of s, read from scenario_file.
nlohmann::json input_fingerprints(const scenario::Scenario& s, const std::filesystem::path& scenario_file);

// Exit 2 naming each input recorded (by input_fingerprints) in `checkpoint` that is now missing or
// different.
void check_inputs_unchanged(const std::map<std::string, std::string>& recorded, const std::filesystem::path& checkpoint);

// Exit 2 unless `recorded` lists exactly the inputs the checkpoint's scenario reads now (`current`, from
// input_names): a hand-edited list (emptied, another scenario's) would let a resume mix inputs.
void check_inputs_complete(const std::map<std::string, std::string>& recorded, const std::set<std::string>& current,
                           const std::filesystem::path& checkpoint);

}  // namespace ergopark::app
