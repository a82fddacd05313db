#pragma once
// Reading a YAML document while collecting every problem at once: each accessor checks presence and
// type, records a Problem (file, line, column, dotted key, expected vs found) instead of throwing, and
// returns std::nullopt so parsing can go on and report the next problem too.
#include "io/count.hpp"
#include "scenario/input_error.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::scenario {

// Every key a loader asked for (present or not), by dotted path ("suburbs[0].controller.kappa"), with
// what it asked for: "number", "integer", "string", "boolean" or "any" (a node it decodes itself).
// tests/unit/schema_test.cpp holds these against scenarios/schema/scenario.schema.json, both ways.
using KeysRead = std::map<std::string, std::set<std::string>>;

class Diagnostics {
 public:
  // `keys_read`, if given, collects every key read through a MapReader on these diagnostics.
  explicit Diagnostics(std::string file, KeysRead* keys_read = nullptr)
      : file_(std::move(file)), keys_read_(keys_read) {}
  const std::string& file() const { return file_; }
  KeysRead* keys_read() const { return keys_read_; }
  void note_read(std::string key, const char* kind) {
    if (keys_read_) (*keys_read_)[std::move(key)].insert(kind);
  }
  void report(const YAML::Mark& mark, std::string key, std::string message);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  const std::vector<Problem>& problems() const { return problems_; }
  // Throws InputError with every problem reported, if any.
  void throw_if_any() const;

 private:
  std::string file_;
  KeysRead* keys_read_;
  std::vector<Problem> problems_;
};

// A YAML mapping being read. Keys not read by the time finish() runs are reported as unknown, with the
// closest known key as a suggestion.
class MapReader {
 public:
  // Reports (and reads as empty) a node that is not a mapping.
  MapReader(Diagnostics& diagnostics, const YAML::Node& node, std::string path);

  bool ok() const { return ok_; }
  const std::string& path() const { return path_; }
  std::string key_path(std::string_view key) const;
  const YAML::Node& node() const { return node_; }
  Diagnostics& diagnostics() const { return diagnostics_; }

  bool has(std::string_view key) const;
  // The child node, or an undefined node (after reporting it, if required) when missing.
  YAML::Node child(std::string_view key, bool required);

  std::optional<double> number(std::string_view key, bool required);
  // A whole number within range (io/count.hpp): "250.7", "-1" or 2^32 for an int is reported, not wrapped.
  std::optional<std::uint64_t> count(std::string_view key, bool required, io::CountRange range);
  std::optional<std::string> text(std::string_view key, bool required);
  std::optional<bool> boolean(std::string_view key, bool required);

  // Checks a value read from `key`: reports "expected <expected>, found <value>" when !valid.
  void check(std::string_view key, bool valid, std::string_view expected, double found);
  void report(std::string_view key, std::string message);

  // Reports keys present but never read; `known` lists what would have been valid.
  void finish();

 private:
  YAML::Mark mark_of(std::string_view key) const;
  YAML::Node lookup(std::string_view key, bool required, const char* kind);

  Diagnostics& diagnostics_;
  YAML::Node node_;
  std::string path_;
  bool ok_ = true;
  std::set<std::string, std::less<>> read_;
};

// The one YAML document of `text` (from `file`): InputError when it is not YAML or holds more than one
// document (yaml-cpp's Load reads the first and ignores the rest).
YAML::Node load_document(const std::string& text, const std::string& file);

// Describes what a node holds ("a mapping", "the string 'x'", ...) for "found ..." messages.
std::string describe(const YAML::Node& node);
// Decodes a scalar as a finite number, or nullopt.
std::optional<double> as_number(const YAML::Node& node);

}  // namespace ergopark::scenario
