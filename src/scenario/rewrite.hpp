#pragma once
// Editing a scenario file's text in place, so a rewritten file (`ergopark tune`) is the input byte for
// byte except for what was changed: comments, key order and flow or block style stay the user's.
#include <string>
#include <vector>

namespace ergopark::scenario {

// The text with the i-th suburb's `controller:` value replaced by controllers[i] (a YAML flow mapping
// such as "{type: lag, alpha: 0, beta: 0.98, kappa: 0.0024, feedforward: 3.2}"), and `comment` (lines,
// each starting with "#") placed before the `suburbs:` key between kTunedBegin and kTunedEnd; an
// earlier such block is replaced. Throws InputError naming `file` if the text is not a scenario with
// one controller per suburb.
std::string with_controllers(const std::string& text, const std::string& file,
                             const std::vector<std::string>& controllers, const std::string& comment);

inline constexpr const char* kTunedBegin = "# --- designed by ergopark tune ---";
inline constexpr const char* kTunedEnd = "# --- end of design ---";

}  // namespace ergopark::scenario
