#include "app/inputs.hpp"

#include "io/input_file.hpp"
#include "scenario/input_error.hpp"

#include <fmt/format.h>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;

// The fingerprint of a file, "" when it cannot be opened. Throws io::InputFileError for a file that is
// no regular file or too large (the run itself refuses those).
std::string fingerprint(const fs::path& file) {
  try {
    return fingerprint_of(io::read_input(file));
  } catch (const io::InputFileError& e) {
    if (e.cannot_open()) return "";
    throw;
  }
}

}  // namespace

std::string fingerprint_of(std::string_view bytes) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", hash);
}

std::vector<fs::path> input_files(const scenario::Scenario& s, const fs::path& scenario_file) {
  std::vector<fs::path> files{scenario_file};
  if (s.sumo) {
    files.push_back(s.sumo->network.directory);  // the folder itself: no output may go inside it
    for (const auto& e : fs::recursive_directory_iterator(s.sumo->network.directory))
      if (e.is_regular_file()) files.push_back(e.path());
    // layout.json may name files outside its folder (the vehicle types beside it, a shared net)
    const sumo::NetworkLayout& n = s.sumo->network;
    files.push_back(n.net_file);
    files.insert(files.end(), n.additional_files.begin(), n.additional_files.end());
    files.insert(files.end(), n.route_files.begin(), n.route_files.end());
  }
  return files;
}

std::set<std::string> input_names(const scenario::Scenario& s, const fs::path& scenario_file) {
  std::set<std::string> names;
  for (const fs::path& f : input_files(s, scenario_file))
    if (!fs::is_directory(f)) names.insert(fs::absolute(f).lexically_normal().string());
  return names;
}

nlohmann::json input_fingerprints(const scenario::Scenario& s, const fs::path& scenario_file) {
  nlohmann::json j = nlohmann::json::object();
  for (const std::string& name : input_names(s, scenario_file)) j[name] = fingerprint(name);
  return j;
}

void check_inputs_unchanged(const std::map<std::string, std::string>& recorded, const fs::path& checkpoint) {
  std::vector<scenario::Problem> problems;
  for (const auto& [file, hash] : recorded) {
    const std::string now = fingerprint(file);
    if (now.empty()) problems.push_back({checkpoint.string(), 0, 0, "inputs", file + ": missing (the interrupted run read it)"});
    else if (now != hash)
      problems.push_back({checkpoint.string(), 0, 0, "inputs",
                          file + ": changed since the interrupted run (resuming would mix runs of two inputs)"});
  }
  if (!problems.empty()) throw scenario::InputError(std::move(problems));
}

void check_inputs_complete(const std::map<std::string, std::string>& recorded, const std::set<std::string>& current,
                           const fs::path& checkpoint) {
  std::vector<scenario::Problem> problems;
  for (const std::string& file : current)
    if (!recorded.contains(file))
      problems.push_back({checkpoint.string(), 0, 0, "inputs",
                          file + ": read by the checkpoint's scenario but not recorded (a checkpoint ergopark wrote lists it)"});
  for (const auto& [file, hash] : recorded)
    if (!current.contains(file))
      problems.push_back({checkpoint.string(), 0, 0, "inputs", file + ": recorded but not read by the checkpoint's scenario"});
  if (!problems.empty()) throw scenario::InputError(std::move(problems));
}

}  // namespace ergopark::app
