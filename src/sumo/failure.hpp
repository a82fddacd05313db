#pragma once
// What a failure of SUMO itself says: SUMO's own words, not just its last line ("Quitting (on error)."
// alone says nothing), as tools/make_network.py reports SUMO's tools.
#include <string>
#include <string_view>

namespace ergopark::sumo {

// The message of a failure, on one line: SUMO's first error (the one that says why; `fallback`, the
// exception's own text, when SUMO printed none), "then:" up to four more distinct error and warning
// messages, "last:" its last message, how many more there were, and where the full log is (which holds
// the options and everything SUMO printed). A message is a line starting with "Error:" or "Warning:"
// with the indented lines after it (SUMO continues "In file ..." so).
std::string failure_message(std::string_view printed, const std::string& fallback, const std::string& log);

}  // namespace ergopark::sumo
