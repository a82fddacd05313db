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

YAML::Node load(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(file, e.mark, "", "expected a YAML scenario: " + e.msg);
  }
}

}  // namespace

std::string with_scalar(const std::string& original, const std::string& file, const std::vector<std::string>& key,
                        const std::string& value) {
  YAML::Node node = load(original, file);
  for (const std::string& k : key) {
    if (!node.IsMap() || !node[k]) return original;
    node = node[k];
  }
  if (!node.IsScalar()) fail(file, node.Mark(), key.back(), "expected a single value");
  const auto begin = static_cast<std::size_t>(node.Mark().pos);
  std::size_t end = begin + node.Scalar().size();
  if (original[begin] == '"' || original[begin] == '\'') {
    end = original.find(original[begin], begin + 1);
    if (end == std::string::npos) fail(file, node.Mark(), key.back(), "expected a closing quote");
    ++end;
  } else if (original.compare(begin, node.Scalar().size(), node.Scalar()) != 0) {
    fail(file, node.Mark(), key.back(), "expected a plain or quoted single-line value");
  }
  std::string text = original;
  text.replace(begin, end - begin, "\"" + value + "\"");
  return text;
}

YAML::Mark suburbs_key(const YAML::Node& root, const std::string& file) {
  for (auto it = root.begin(); root.IsMap() && it != root.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == "suburbs" && it->second.IsSequence()) return it->first.Mark();
  fail(file, YAML::Mark{}, "suburbs", "expected a list of suburbs");
}

std::string with_suburb_values(const std::string& original, const std::string& file, const std::string& key,
                               const std::function<std::string(std::size_t, const YAML::Node&)>& edit) {
  std::string text = original;
  const YAML::Node root = load(text, file);
  suburbs_key(root, file);
  const YAML::Node suburbs = root["suburbs"];
  std::vector<Span> spans;
  for (std::size_t i = 0; i < suburbs.size(); ++i) {
    const YAML::Node suburb = suburbs[i];
    bool found = false;
    for (auto it = suburb.begin(); suburb.IsMap() && it != suburb.end(); ++it) {
      if (!it->first.IsScalar() || it->first.Scalar() != key) continue;
      found = true;
      const auto at = static_cast<std::size_t>(it->first.Mark().pos);
      const std::size_t colon = text.find(':', at);
      const auto value = static_cast<std::size_t>(it->second.Mark().pos);
      const bool flow = value < text.size() && text[value] == '{';
      const std::size_t end =
          flow ? flow_end(text, value) : block_end(text, colon, static_cast<std::size_t>(it->first.Mark().column));
      if (colon == std::string::npos || end == std::string::npos)
        fail(file, it->first.Mark(), key, "expected a " + key + " mapping");
      spans.push_back(Span{colon + 1, end, " " + edit(i, it->second)});
    }
    if (!found) fail(file, suburb.Mark(), key, "expected a " + key + " for every suburb");
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin > b.begin; });
  for (const Span& s : spans) text.replace(s.begin, s.end - s.begin, s.replacement);
  return text;
}

std::string flow_yaml(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string with_design_comment(const std::string& original, const std::string& file, const std::string& comment) {
  std::string text = without_design_block(original);
  const YAML::Mark mark = suburbs_key(load(text, file), file);
  const std::size_t at = line_start(text, static_cast<std::size_t>(mark.pos));
  text.insert(at, std::string(kTunedBegin) + "\n" + comment + (comment.empty() || comment.back() == '\n' ? "" : "\n") +
                      kTunedEnd + "\n");
  return text;
}

}  // namespace ergopark::scenario
