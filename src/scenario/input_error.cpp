#include "scenario/input_error.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace ergopark::scenario {
namespace {

std::string join(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += '\n';
    text += p.to_string();
  }
  return text;
}

}  // namespace

std::string Problem::to_string() const {
  const std::string where = line > 0 ? fmt::format("{}:{}:{}", file, line, column) : file;
  return key.empty() ? fmt::format("{}: {}", where, message) : fmt::format("{}: {}: {}", where, key, message);
}

InputError::InputError(std::vector<Problem> problems) : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

std::string read_input_file(const std::string& path, const std::string& unreadable) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({Problem{path, 0, 0, "", unreadable}});
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ergopark::scenario
