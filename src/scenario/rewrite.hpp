#pragma once
// Editing a scenario file's text in place, so a rewritten file (`ergopark tune`) is the input byte for
// byte except for what was changed: comments, key order and flow or block style stay the user's.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::scenario {

// The text with each suburb's value at `key` (controller, filter, ...) replaced by what `edit` makes of
// it: a YAML flow mapping such as "{type: lag, alpha: 0, beta: 0.98, kappa: 0.0024, feedforward: 3.2}".
// Throws InputError naming `file` if the text is not a scenario whose every suburb has that key.
std::string with_suburb_values(const std::string& text, const std::string& file, const std::string& key,
                               const std::function<std::string(std::size_t suburb, const YAML::Node& value)>& edit);

// A node in YAML's flow style, on one line.
std::string flow_yaml(const YAML::Node& node);

// A comment block that a command writes into a scenario (and replaces when it writes again).
struct CommentBlock {
  const char* begin;   // its first line
  const char* end;     // its last line
  const char* before;  // the top-level key it precedes
};
inline constexpr CommentBlock kDesignBlock{"# --- designed by ergopark tune ---", "# --- end of design ---", "suburbs"};
inline constexpr CommentBlock kEstimationBlock{"# --- estimated by ergopark estimate ---", "# --- end of estimation ---",
                                               "classes"};

// The text with `comment` (lines, each starting with "#") in `block` before its key; an earlier such
// block is replaced. Throws InputError naming `file` if the text has no such key.
std::string with_comment_block(const std::string& text, const std::string& file, const CommentBlock& block,
                               const std::string& comment);

// The text with the scalar at `key` (a path of mapping keys from the top, e.g. {"plant", "network"})
// replaced by `value`; the text unchanged when the key is absent.
std::string with_scalar(const std::string& text, const std::string& file, const std::vector<std::string>& key,
                        const std::string& value);

struct Scenario;
// The text of scenario s to be written at `out`, its SUMO network (named relative to the scenario file)
// named relative to where `out` is; unchanged for an abstract plant or the same folder.
std::string with_network_from(const std::string& text, const Scenario& s, const std::filesystem::path& out);

// The text with the top-level `key: value`: its value replaced, or the line added before the
// top-level key `before` when absent.
std::string with_top_level_scalar(const std::string& text, const std::string& file, const std::string& key,
                                  const std::string& value, const std::string& before);

// The text with items of the top-level list `list` (classes, ...) replaced by the lines `edit` makes of
// them (block YAML, unindented; written at the item's indentation), those for which it returns lines.
// Comments within a replaced item go with it; everything else stays as it was.
std::string with_list_items(const std::string& text, const std::string& file, const std::string& list,
                            const std::function<std::optional<std::string>(std::size_t item, const YAML::Node& value)>& edit);

}  // namespace ergopark::scenario
