#pragma once
// Which SUMO command-line options a scenario's sumo_options (or --sumo-option) may pass. An allow-list
// of simulation options: anything else could write files (outputs, --log, --save-configuration,
// --output-prefix), open ports (--remote-port), replace what ergopark loads (-c, --net-file,
// --additional-files, --seed) or end SUMO early (--end, --version, --help), and SUMO has hundreds. Each
// allowed option's value is checked by kind (a number, a known name, true/false): a value is never a
// path or another option ("--time-to-teleport --tripinfo-output=/x").
#include <string>
#include <vector>

namespace ergopark::sumo {

// One message per refused word of `words` (empty when all pass), each naming the word.
std::vector<std::string> sumo_option_problems(const std::vector<std::string>& words);

}  // namespace ergopark::sumo
