#include "sumo/failure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>
#include <vector>

namespace ergopark::sumo {

std::string failure_message(std::string_view printed, const std::string& fallback, const std::string& log) {
  // SUMO's messages: a line that does not start with a space begins one.
  std::vector<std::string> messages;
  std::istringstream in{std::string(printed)};
  for (std::string line; std::getline(in, line);) {
    const std::size_t text = line.find_first_not_of(" \t\r");
    if (text == std::string::npos) continue;
    const std::string trimmed = line.substr(text, line.find_last_not_of(" \t\r") + 1 - text);
    if (text > 0 && !messages.empty()) messages.back() += " " + trimmed;
    else messages.push_back(trimmed);
  }
  const auto starts = [](const std::string& m, const char* prefix) { return m.rfind(prefix, 0) == 0; };
  std::vector<std::string> telling;  // distinct errors and warnings, in order
  for (const auto& m : messages)
    if ((starts(m, "Error:") || starts(m, "Warning:")) && std::find(telling.begin(), telling.end(), m) == telling.end())
      telling.push_back(m);
  const auto first_error = std::find_if(telling.begin(), telling.end(), [&](const auto& m) { return starts(m, "Error:"); });
  const std::string shown = first_error != telling.end() ? *first_error : !telling.empty() ? telling.front() : fallback;
  std::vector<std::string> more;
  for (const auto& m : telling)
    if (m != shown && more.size() < 4) more.push_back(m);
  if (!messages.empty() && messages.back() != shown &&
      std::find(more.begin(), more.end(), messages.back()) == more.end())
    more.push_back(messages.back());
  // One line, as every error of ergopark's (an MPI rank appends its number to it), in parts split by " | "
  // (not "; ", which CMake-driven tests would read as list separators).
  std::string out = shown;
  std::vector<std::string> others(more.begin(), more.end());
  const bool last_is_other = !more.empty() && std::find(telling.begin(), telling.end(), more.back()) == telling.end();
  if (last_is_other) others.pop_back();
  if (!others.empty()) {
    out += " | then: " + others.front();
    for (std::size_t i = 1; i < others.size(); ++i) out += " | " + others[i];
  }
  if (last_is_other) out += " | last: " + more.back();
  const std::size_t told = 1 + others.size();
  if (telling.size() > told) out += fmt::format(" | {} more error and warning lines", telling.size() - told);
  if (!log.empty()) out += " | full log (with SUMO's options): " + log;
  return out;
}

}  // namespace ergopark::sumo
