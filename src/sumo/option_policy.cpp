#include "sumo/option_policy.hpp"

#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <map>

namespace ergopark::sumo {
namespace {

// What an allowed option's value may be: SUMO reads a path or another option from any value it is
// given, so each value is checked by its kind, not only its name.
enum class Takes { number, routing_algorithm, collision_action, nothing };

// Options that change how SUMO simulates and nothing else (the list in docs/reliability.md, "SUMO options"): a value
// option is "--name V" or "--name=V", a flag "--name", "--name true|false" or "--name=true|false".
const std::map<std::string, Takes>& allowed() {
  static const std::map<std::string, Takes> options{
      {"--time-to-teleport", Takes::number},
      {"--time-to-teleport.highways", Takes::number},
      {"--time-to-impatience", Takes::number},
      {"--max-depart-delay", Takes::number},
      {"--waiting-time-memory", Takes::number},
      {"--ignore-junction-blocker", Takes::number},
      {"--routing-algorithm", Takes::routing_algorithm},
      {"--weights.random-factor", Takes::number},
      {"--device.rerouting.probability", Takes::number},
      {"--device.rerouting.period", Takes::number},
      {"--device.rerouting.adaptation-steps", Takes::number},
      {"--device.rerouting.adaptation-interval", Takes::number},
      {"--default.action-step-length", Takes::number},
      {"--default.speeddev", Takes::number},
      {"--lateral-resolution", Takes::number},
      {"--collision.action", Takes::collision_action},
      {"--collision.stoptime", Takes::number},
      {"--collision.mingap-factor", Takes::number},
      {"--step-method.ballistic", Takes::nothing},
      {"--collision.check-junctions", Takes::nothing},
      {"--eager-insert", Takes::nothing},
      {"--ignore-route-errors", Takes::nothing},
      {"--parking.maneuver", Takes::nothing},
      {"--no-warnings", Takes::nothing},
      {"--no-internal-links", Takes::nothing},
      // Mesoscopic queue model (used on meso days, ignored on micro ones)
      {"--meso-edgelength", Takes::number},
      {"--meso-tauff", Takes::number},
      {"--meso-taufj", Takes::number},
      {"--meso-taujf", Takes::number},
      {"--meso-taujj", Takes::number},
      {"--meso-jam-threshold", Takes::number},
      {"--meso-multi-queue", Takes::nothing},
      {"--meso-lane-queue", Takes::nothing},
      {"--meso-junction-control", Takes::nothing},
      {"--meso-junction-control.limited", Takes::nothing},
      {"--meso-tls-penalty", Takes::number},
      {"--meso-tls-flow-penalty", Takes::number},
      {"--meso-minor-penalty", Takes::number},
      {"--meso-overtaking", Takes::nothing},
      {"--meso-recheck", Takes::number},
  };
  return options;
}

// "" when `value` suits `kind`, else what was expected. SUMO 1.15's names (sumo --help).
std::string value_problem(Takes kind, const std::string& value) {
  const auto one_of = [&value](std::initializer_list<const char*> names, const char* expected) -> std::string {
    for (const char* name : names)
      if (value == name) return "";
    return expected;
  };
  switch (kind) {
    case Takes::number: {
      char* end = nullptr;
      const double number = std::strtod(value.c_str(), &end);
      return !value.empty() && end == value.c_str() + value.size() && std::isfinite(number) ? "" : "a number";
    }
    case Takes::routing_algorithm:
      return one_of({"dijkstra", "astar", "CH", "CHWrapper"}, "one of dijkstra, astar, CH, CHWrapper");
    case Takes::collision_action:
      return one_of({"none", "warn", "teleport", "remove"}, "one of none, warn, teleport, remove");
    case Takes::nothing:
      return one_of({"true", "false"}, "no value, or =true or =false");
  }
  return "";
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
    std::string value;
    if (equals != std::string::npos) value = word.substr(equals + 1);
    else if (it->second == Takes::nothing) {
      // SUMO also reads a flag's value from the next word ("--no-step-log true", as ergopark passes it).
      value = i + 1 < words.size() && (words[i + 1] == "true" || words[i + 1] == "false") ? words[++i] : "true";
    } else if (++i == words.size()) {
      problems.push_back("SUMO option '" + name + "' expects a value after it");
      continue;
    } else value = words[i];
    if (const std::string expected = value_problem(it->second, value); !expected.empty())
      problems.push_back("SUMO option '" + name + "': expected " + expected + ", found '" + value + "'");
  }
  return problems;
}

}  // namespace ergopark::sumo
