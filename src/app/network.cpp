#include "app/network.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace ergopark::app {

CLI::App* add_network_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "network", "Build a network folder from a SUMO net + additional files (--net, --additional), a .sumocfg or an "
                 "OSM extract (--osm): locations by parkingArea ID (--city, --suburb NAME=IDs), location-aware "
                 "rerouters, homes that reach every area, CBD edges, layout.json and a report (--help: all options)");
  // Everything after `network`, --help included, is the tool's: CLI11 leaves it in remaining().
  sub->prefix_command();
  sub->set_help_flag();
  return sub;
}

int command_network(const std::vector<std::string>& args) {
  std::vector<std::string> words{ERGOPARK_PYTHON, ERGOPARK_SOURCE_DIR "/tools/make_network.py"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::setenv("SUMO_HOME", "/usr/share/sumo", 0);  // Debian's; a SUMO_HOME already set wins
  ::execv(argv[0], argv.data());
  throw std::runtime_error(std::string("cannot run ") + ERGOPARK_PYTHON + " for tools/make_network.py: " +
                           std::strerror(errno));
}

}  // namespace ergopark::app
