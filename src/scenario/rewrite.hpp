#pragma once
// Editing a scenario file's text in place, so a rewritten file (`ergopark tune`) is the input byte for
// byte except for what was changed: comments, key order and flow or block style stay the user's.
#include <yaml-cpp/yaml.h>

#include <functional>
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

// The text with `comment` (lines, each starting with "#") before the `suburbs:` key, between kTunedBegin
// and kTunedEnd; an earlier such block is replaced.
std::string with_design_comment(const std::string& text, const std::string& file, const std::string& comment);

// The text with the scalar at `key` (a path of mapping keys from the top, e.g. {"plant", "network"})
// replaced by `value`; the text unchanged when the key is absent.
std::string with_scalar(const std::string& text, const std::string& file, const std::vector<std::string>& key,
                        const std::string& value);

inline constexpr const char* kTunedBegin = "# --- designed by ergopark tune ---";
inline constexpr const char* kTunedEnd = "# --- end of design ---";

}  // namespace ergopark::scenario
