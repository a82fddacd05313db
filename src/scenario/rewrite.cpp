#include "scenario/rewrite.hpp"

#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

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

// The text without an earlier such block (its begin .. end lines).
std::string without_block(std::string text, const CommentBlock& block) {
  const std::size_t begin = text.find(block.begin);
  if (begin == std::string::npos) return text;
  const std::size_t end_marker = text.find(block.end, begin);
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

// The top-level key `key` (whose value is a list when `list`).
YAML::Mark top_level_key(const YAML::Node& root, const std::string& file, const std::string& key, bool list) {
  for (auto it = root.begin(); root.IsMap() && it != root.end(); ++it)
    if (it->first.IsScalar() && it->first.Scalar() == key && (!list || it->second.IsSequence())) return it->first.Mark();
  fail(file, YAML::Mark{}, key, list ? "expected a list of " + key : "expected a top-level " + key);
}

std::string with_suburb_values(const std::string& original, const std::string& file, const std::string& key,
                               const std::function<std::string(std::size_t, const YAML::Node&)>& edit) {
  std::string text = original;
  const YAML::Node root = load(text, file);
  top_level_key(root, file, "suburbs", true);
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

std::string with_comment_block(const std::string& original, const std::string& file, const CommentBlock& block,
                               const std::string& comment) {
  std::string text = without_block(original, block);
  const YAML::Mark mark = top_level_key(load(text, file), file, block.before, false);
  const std::size_t at = line_start(text, static_cast<std::size_t>(mark.pos));
  text.insert(at, std::string(block.begin) + "\n" + comment + (comment.empty() || comment.back() == '\n' ? "" : "\n") +
                      block.end + "\n");
  return text;
}

std::string with_network_from(const std::string& text, const Scenario& s, const std::filesystem::path& out) {
  namespace fs = std::filesystem;
  if (!s.sumo) return text;
  const fs::path network = fs::weakly_canonical(fs::absolute(s.sumo->network.directory));
  const fs::path out_dir = fs::weakly_canonical(fs::absolute(out).parent_path());
  if (fs::weakly_canonical(fs::absolute(s.path).parent_path()) == out_dir) return text;
  return with_scalar(text, s.path.string(), {"plant", "network"}, fs::relative(network, out_dir).string());
}

std::string with_top_level_scalar(const std::string& original, const std::string& file, const std::string& key,
                                  const std::string& value, const std::string& before) {
  const YAML::Node root = load(original, file);
  if (root.IsMap() && root[key]) return with_scalar(original, file, {key}, value);
  const YAML::Mark mark = top_level_key(root, file, before, false);
  std::string text = original;
  text.insert(line_start(text, static_cast<std::size_t>(mark.pos)), key + ": \"" + value + "\"\n");  // as with_scalar writes it
  return text;
}

std::string with_list_items(const std::string& original, const std::string& file, const std::string& list,
                            const std::function<std::optional<std::string>(std::size_t, const YAML::Node&)>& edit) {
  std::string text = original;
  const YAML::Node root = load(text, file);
  top_level_key(root, file, list, true);
  const YAML::Node items = root[list];
  std::vector<Span> spans;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YAML::Node item = items[i];
    const std::optional<std::string> lines = edit(i, item);
    if (!lines) continue;
    const auto begin = static_cast<std::size_t>(item.Mark().pos);
    const auto column = static_cast<std::size_t>(item.Mark().column);
    const bool flow = begin < text.size() && text[begin] == '{';
    const std::size_t end = flow ? flow_end(text, begin) : column == 0 ? std::string::npos : block_end(text, begin, column - 1);
    if (end == std::string::npos) fail(file, item.Mark(), list, "expected an item of " + list + " in block or flow style");
    std::string indented;
    for (std::size_t from = 0; from < lines->size();) {
      std::size_t nl = lines->find('\n', from);
      if (nl == std::string::npos) nl = lines->size();
      if (nl > from) indented += (indented.empty() ? "" : "\n" + std::string(column, ' ')) + lines->substr(from, nl - from);
      from = nl + 1;
    }
    spans.push_back(Span{begin, end, indented});
  }
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.begin > b.begin; });
  for (const Span& s : spans) text.replace(s.begin, s.end - s.begin, s.replacement);
  return text;
}

}  // namespace ergopark::scenario
