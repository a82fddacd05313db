#include "app/inputs.hpp"

#include "scenario/input_error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iterator>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;

// 64-bit FNV-1a of the file's bytes, as 16 hex digits; "" when it cannot be read.
std::string fingerprint(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::uint64_t hash = 14695981039346656037ULL;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) {
    hash ^= static_cast<unsigned char>(*it);
    hash *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", hash);
}

}  // namespace

nlohmann::json input_fingerprints(const scenario::Scenario& s, const fs::path& scenario_file) {
  std::vector<fs::path> files{scenario_file};
  if (s.sumo) {
    for (const auto& e : fs::recursive_directory_iterator(s.sumo->network.directory))
      if (e.is_regular_file()) files.push_back(e.path());
    // layout.json may name files outside its folder (the vehicle types beside it, a shared net)
    const sumo::NetworkLayout& n = s.sumo->network;
    files.push_back(n.net_file);
    files.insert(files.end(), n.additional_files.begin(), n.additional_files.end());
    files.insert(files.end(), n.route_files.begin(), n.route_files.end());
  }
  nlohmann::json j = nlohmann::json::object();
  for (const fs::path& f : files) {
    const std::string name = fs::absolute(f).lexically_normal().string();
    if (!j.contains(name)) j[name] = fingerprint(f);
  }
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

}  // namespace ergopark::app
