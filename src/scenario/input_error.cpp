#include "scenario/input_error.hpp"

#include "io/input_file.hpp"

#include <fmt/format.h>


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
  try {
    return io::read_input(path);
  } catch (const io::InputFileError& e) {
    throw InputError({Problem{path, 0, 0, "", e.cannot_open() ? unreadable : e.reason()}});
  }
}

}  // namespace ergopark::scenario
