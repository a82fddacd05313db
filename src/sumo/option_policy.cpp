#include "sumo/option_policy.hpp"

#include <map>

namespace ergopark::sumo {
namespace {

enum class Takes { value, nothing };

// Options that change how SUMO simulates and nothing else (the list in docs/reliability.md, "SUMO options"): a value
// option is "--name V" or "--name=V", a flag "--name", "--name true|false" or "--name=true|false".
const std::map<std::string, Takes>& allowed() {
  static const std::map<std::string, Takes> options{
      {"--time-to-teleport", Takes::value},
      {"--time-to-teleport.highways", Takes::value},
      {"--time-to-impatience", Takes::value},
      {"--max-depart-delay", Takes::value},
      {"--waiting-time-memory", Takes::value},
      {"--ignore-junction-blocker", Takes::value},
      {"--routing-algorithm", Takes::value},
      {"--weights.random-factor", Takes::value},
      {"--device.rerouting.probability", Takes::value},
      {"--device.rerouting.period", Takes::value},
      {"--device.rerouting.adaptation-steps", Takes::value},
      {"--device.rerouting.adaptation-interval", Takes::value},
      {"--default.action-step-length", Takes::value},
      {"--default.speeddev", Takes::value},
      {"--lateral-resolution", Takes::value},
      {"--collision.action", Takes::value},
      {"--collision.stoptime", Takes::value},
      {"--collision.mingap-factor", Takes::value},
      {"--step-method.ballistic", Takes::nothing},
      {"--collision.check-junctions", Takes::nothing},
      {"--eager-insert", Takes::nothing},
      {"--ignore-route-errors", Takes::nothing},
      {"--parking.maneuver", Takes::nothing},
      {"--no-warnings", Takes::nothing},
      {"--no-internal-links", Takes::nothing},
  };
  return options;
}

}  // namespace

std::vector<std::string> sumo_option_problems(const std::vector<std::string>& words) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    const std::size_t equals = word.find('=');
    const std::string name = word.substr(0, equals);
    const auto it = allowed().find(name);
    if (it == allowed().end()) {
      problems.push_back(name.rfind('-', 0) == 0
                             ? "SUMO option '" + name + "' is not allowed (only simulation options are: see docs/reliability.md, "
                                                        "'SUMO options'; files, ports, the net and the run's end are ergopark's)"
                             : "expected a SUMO option, found '" + word + "'");
      continue;
    }
    if (it->second == Takes::nothing) {
      // SUMO also reads a flag's value from the next word ("--no-step-log true", as ergopark passes it).
      if (equals == std::string::npos && i + 1 < words.size() && (words[i + 1] == "true" || words[i + 1] == "false")) {
        ++i;
        continue;
      }
      const std::string value = equals == std::string::npos ? "true" : word.substr(equals + 1);
      if (value != "true" && value != "false")
        problems.push_back("SUMO option '" + name + "' is a flag: expected no value, or =true or =false, found '" + value + "'");
    } else if (equals == std::string::npos && ++i == words.size()) {
      problems.push_back("SUMO option '" + name + "' expects a value after it");
    }
  }
  return problems;
}

}  // namespace ergopark::sumo
