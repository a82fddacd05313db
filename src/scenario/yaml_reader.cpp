#include "scenario/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string_view>
#include <fmt/format.h>

namespace ergopark::scenario {
namespace {

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Where a second document starts (0-based line), if the text has one: a `---` at column 0 after the
// first document's content, or content after a `...` end marker. Scanned, not parsed: yaml-cpp 0.7's
// LoadAll, which would tell, loops without end on some malformed input (found by the fuzzer: a 373-byte
// scenario ran for minutes and gigabytes), while Load, which reads the first document only, does not.
std::optional<int> second_document_line(const std::string& text) {
  bool content = false, ended = false;
  int line = 0;
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view l(text.data() + start, end - start);
    start = end + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    const auto marker = [&l](std::string_view m) {
      return l.substr(0, 3) == m && (l.size() == 3 || l[3] == ' ' || l[3] == '\t');
    };
    const std::size_t first = l.find_first_not_of(" \t");
    const bool blank = first == std::string_view::npos || l[first] == '#';
    if (marker("---")) {
      if (content || ended) return line;
      const std::size_t rest = l.find_first_not_of(" \t", 3);
      content = rest != std::string_view::npos && l[rest] != '#';  // `--- {a: 1}` starts with content
    } else if (marker("...")) {
      ended = true;
    } else if (!blank && !(l.front() == '%' && !content)) {  // directives precede a document
      if (ended) return line;
      content = true;
    }
  }
  return std::nullopt;
}

}  // namespace

void Diagnostics::report(const YAML::Mark& mark, std::string key, std::string message) {
  const bool known = mark.line >= 0 && !mark.is_null();
  problems_.push_back(Problem{file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, std::move(key),
                              std::move(message)});
}

void Diagnostics::throw_if_any() const {
  if (!problems_.empty()) throw InputError(problems_);
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
  }
  return "something else";
}

std::optional<double> as_number(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) return std::nullopt;
  return value;
}

YAML::Node load_document(const std::string& text, const std::string& file) {
  Diagnostics d(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    d.report(e.mark, "", "not valid YAML: " + e.msg);
  }
  if (const auto line = second_document_line(text); line && d.empty()) {
    YAML::Mark mark;
    mark.line = *line;
    d.report(mark, "", "file holds more than one YAML document (a second '---'?): expected one");
  }
  d.throw_if_any();
  return root;
}

MapReader::MapReader(Diagnostics& diagnostics, const YAML::Node& node, std::string path)
    : diagnostics_(diagnostics), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) {
    diagnostics_.report(node_.Mark(), path_, "expected a mapping, found " + describe(node_));
    ok_ = false;
    return;
  }
  // yaml-cpp keeps both entries of a repeated key and a lookup finds one of them: refuse the repeat.
  std::map<std::string, YAML::Mark, std::less<>> first;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) {
      diagnostics_.report(entry.first.Mark(), path_, "expected a key that is a plain name, found " + describe(entry.first));
      continue;
    }
    const auto [seen, fresh] = first.emplace(entry.first.Scalar(), entry.first.Mark());
    if (!fresh)
      diagnostics_.report(entry.first.Mark(), key_path(entry.first.Scalar()),
                          fmt::format("duplicate key (first at line {}): expected each key once", seen->second.line + 1));
  }
}

std::string MapReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) const { return ok_ && node_[std::string(key)].IsDefined(); }

YAML::Mark MapReader::mark_of(std::string_view key) const {
  const YAML::Node value = ok_ ? node_[std::string(key)] : YAML::Node();
  return value.IsDefined() ? value.Mark() : node_.Mark();
}

YAML::Node MapReader::child(std::string_view key, bool required) { return lookup(key, required, "any"); }

YAML::Node MapReader::lookup(std::string_view key, bool required, const char* kind) {
  read_.emplace(key);
  diagnostics_.note_read(key_path(key), kind);
  if (has(key)) return node_[std::string(key)];
  if (required && ok_) diagnostics_.report(node_.Mark(), key_path(key), "missing (required)");
  return YAML::Node(YAML::NodeType::Undefined);
}

std::optional<double> MapReader::number(std::string_view key, bool required) {
  const YAML::Node value = lookup(key, required, "number");
  if (!value.IsDefined()) return std::nullopt;
  if (auto n = as_number(value)) return n;
  diagnostics_.report(value.Mark(), key_path(key), "expected a number, found " + describe(value));
  return std::nullopt;
}

std::optional<std::uint64_t> MapReader::count(std::string_view key, bool required, io::CountRange range) {
  const YAML::Node value = lookup(key, required, "integer");
  if (!value.IsDefined()) return std::nullopt;
  std::uint64_t n = 0;
  std::string problem = value.IsScalar() ? io::count_problem(value.Scalar(), range, n)
                                         : "expected a whole number, found " + describe(value);
  if (problem.empty()) return n;
  diagnostics_.report(value.Mark(), key_path(key), std::move(problem));
  return std::nullopt;
}
std::optional<std::string> MapReader::text(std::string_view key, bool required) {
  const YAML::Node value = lookup(key, required, "string");
  if (!value.IsDefined()) return std::nullopt;
  if (value.IsScalar()) return value.Scalar();
  diagnostics_.report(value.Mark(), key_path(key), "expected a string, found " + describe(value));
  return std::nullopt;
}

std::optional<bool> MapReader::boolean(std::string_view key, bool required) {
  const YAML::Node value = lookup(key, required, "boolean");
  if (!value.IsDefined()) return std::nullopt;
  bool b = false;
  if (value.IsScalar() && YAML::convert<bool>::decode(value, b)) return b;
  diagnostics_.report(value.Mark(), key_path(key), "expected true or false, found " + describe(value));
  return std::nullopt;
}

void MapReader::check(std::string_view key, bool valid, std::string_view expected, double found) {
  if (!valid) diagnostics_.report(mark_of(key), key_path(key), fmt::format("expected {}, found {}", expected, found));
}

void MapReader::report(std::string_view key, std::string message) {
  diagnostics_.report(mark_of(key), key_path(key), std::move(message));
}

void MapReader::finish() {
  if (!ok_) return;
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>("");
    if (read_.count(key)) continue;
    std::string suggestion;
    std::size_t best = 3;  // suggest only near misses
    for (const auto& known : read_) {
      const std::size_t d = edit_distance(key, known);
      if (d < best) best = d, suggestion = known;
    }
    std::string known_list;
    for (const auto& known : read_) known_list += (known_list.empty() ? "" : ", ") + known;
    diagnostics_.report(entry.first.Mark(), key_path(key),
                        "unknown key" + (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                            "; expected one of: " + known_list);
  }
}

}  // namespace ergopark::scenario
