#include "scenario/rewrite.hpp"

#include "scenario/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <stdexcept>

namespace ergopark::scenario {
namespace {

struct Span {
  std::size_t begin, end;  // [begin, end) of the text
  std::string replacement;
};

[[noreturn]] void fail(const std::string& file, const YAML::Mark& mark, const std::string& key, const std::string& what) {
  throw InputError({Problem{file, mark.line + 1, mark.column + 1, key, what}});
}

std::size_t line_start(const std::string& text, std::size_t pos) {
  const std::size_t nl = pos == 0 ? std::string::npos : text.rfind('\n', pos - 1);
  return nl == std::string::npos ? 0 : nl + 1;
}

// The end of a flow collection starting at `open` ('{' or '['): the position after its closing bracket.
std::size_t flow_end(const std::string& text, std::size_t open) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = open; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') quote = c;
    else if (c == '{' || c == '[') ++depth;
    else if ((c == '}' || c == ']') && --depth == 0) return i + 1;
  }
  return std::string::npos;
}

// The end of a block value under a key at `key_column`: the end of the last line indented deeper.
std::size_t block_end(const std::string& text, std::size_t from, std::size_t key_column) {
  std::size_t end = text.find('\n', from);
  if (end == std::string::npos) return text.size();
  for (std::size_t start = end + 1; start < text.size();) {
    std::size_t next = text.find('\n', start);
    if (next == std::string::npos) next = text.size();
    const std::size_t indent = text.find_first_not_of(' ', start) - start;
    const bool blank = start + indent >= next || text[start + indent] == '#';
    if (!blank && indent <= key_column) break;
    if (!blank) end = next;
    start = next + 1;
  }
  return end;
}

// The text without an earlier design block (kTunedBegin .. kTunedEnd lines).
std::string without_design_block(std::string text) {
  const std::size_t begin = text.find(kTunedBegin);
  if (begin == std::string::npos) return text;
  const std::size_t end_marker = text.find(kTunedEnd, begin);
  if (end_marker == std::string::npos) return text;
  std::size_t end = text.find('\n', end_marker);
  end = end == std::string::npos ? text.size() : end + 1;
  text.erase(line_start(text, begin), end - line_start(text, begin));
  return text;
}

}  // namespace

std::string with_controllers(const std::string& original, const std::string& file,
                             const std::vector<std::string>& controllers, const std::string& comment) {
  std::string text = without_design_block(original);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(file, e.mark, "", "expected a YAML scenario: " + e.msg);
  }
  std::vector<Span> spans;
  YAML::Mark suburbs_mark;
  YAML::Node suburbs;
  for (auto it = root.begin(); it != root.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == "suburbs") {
      suburbs_mark = it->first.Mark();
      suburbs = it->second;
    }
  if (!suburbs || !suburbs.IsSequence() || suburbs.size() != controllers.size())
    fail(file, suburbs_mark, "suburbs", "expected a list of " + std::to_string(controllers.size()) + " suburbs");
  for (std::size_t i = 0; i < suburbs.size(); ++i) {
    const YAML::Node suburb = suburbs[i];
    bool found = false;
    for (auto it = suburb.begin(); suburb.IsMap() && it != suburb.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != "controller") continue;
      found = true;
      const auto key = static_cast<std::size_t>(it->first.Mark().pos);
      const std::size_t colon = text.find(':', key);
      const auto value = static_cast<std::size_t>(it->second.Mark().pos);
      const bool flow = value < text.size() && text[value] == '{';
      const std::size_t end =
          flow ? flow_end(text, value) : block_end(text, colon, static_cast<std::size_t>(it->first.Mark().column));
      if (colon == std::string::npos || end == std::string::npos)
        fail(file, it->first.Mark(), "controller", "expected a controller mapping");
      spans.push_back(Span{colon + 1, end, " " + controllers[i]});
    }
    if (!found) fail(file, suburb.Mark(), "controller", "expected a controller for every suburb");
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin > b.begin; });
  for (const Span& s : spans) text.replace(s.begin, s.end - s.begin, s.replacement);
  if (!comment.empty()) {
    const std::size_t at = line_start(text, static_cast<std::size_t>(suburbs_mark.pos));
    text.insert(at, std::string(kTunedBegin) + "\n" + comment + (comment.back() == '\n' ? "" : "\n") + kTunedEnd + "\n");
  }
  return text;
}

}  // namespace ergopark::scenario
