#include "app/network.hpp"

#include "app/tune.hpp"
#include "loop/interrupt.hpp"

#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>

namespace ergopark::app {
namespace {

// --scenario-out's value among the tool's words, if given.
std::optional<std::string> scenario_out(const std::vector<std::string>& args) {
  const std::string option = "--scenario-out";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == option && i + 1 < args.size()) return args[i + 1];
    if (args[i].rfind(option + "=", 0) == 0) return args[i].substr(option.size() + 1);
  }
  return std::nullopt;
}

// Runs the tool and waits for it: its exit code, or 1 when a signal ended it. A stop asked of ergopark
// (SIGINT, SIGTERM) is passed on to the tool, which removes what it was building; then Interrupted.
int run_tool(const std::vector<std::string>& args) {
  std::vector<std::string> words{ERGOPARK_PYTHON, ERGOPARK_SOURCE_DIR "/tools/make_network.py"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  ::setenv("SUMO_HOME", "/usr/share/sumo", 0);  // Debian's; a SUMO_HOME already set wins
  const pid_t child = ::fork();
  if (child < 0) throw std::runtime_error(std::string("cannot start tools/make_network.py: ") + std::strerror(errno));
  if (child == 0) {
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "error: cannot run %s for tools/make_network.py: %s\n", ERGOPARK_PYTHON, std::strerror(errno));
    ::_exit(1);
  }
  // Polled, not a blocking waitpid: the stop handlers restart system calls, so a blocked wait would not
  // see a stop until the tool ended by itself.
  int status = 0;
  bool passed_on = false;
  for (pid_t done; (done = ::waitpid(child, &status, WNOHANG)) != child;) {
    if (done < 0 && errno != EINTR) throw std::runtime_error(std::string("waiting for tools/make_network.py: ") + std::strerror(errno));
    if (loop::stop_requested() && !passed_on) {
      ::kill(child, SIGTERM);
      passed_on = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (passed_on) throw loop::Interrupted();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

CLI::App* add_network_command(CLI::App& app) {
  CLI::App* sub = app.add_subcommand(
      "network", "Build a network folder from a SUMO net + additional files (--net, --additional), a .sumocfg or an "
                 "OSM extract (--osm): locations by parkingArea ID or by place (--city, --suburb NAME=: IDs, xy:X,Y,R, "
                 "latlon:LAT,LON,R, polygon:..., name:TEXT; --list-areas, --areas-geojson F show the areas), "
                 "location-aware rerouters, homes that reach every area, CBD edges, layout.json and a report; "
                 "--scenario-out: a starting scenario on it (--help: all options)");
  // Everything after `network`, --help included, is the tool's: CLI11 leaves it in remaining().
  sub->prefix_command();
  sub->set_help_flag();
  return sub;
}

int command_network(const std::vector<std::string>& args) {
  const int code = run_tool(args);
  const std::optional<std::string> scenario = scenario_out(args);
  if (code != 0 || !scenario) return code;
  // The starting scenario's controllers are placeholders: tune designs them from its drivers' logit.
  TuneArgs tune;
  tune.scenario = tune.out = *scenario;
  return command_tune(tune);
}

}  // namespace ergopark::app
