#include "sumo/traffic.hpp"

#include "io/atomic_write.hpp"
#include "loop/interrupt.hpp"
#include "sumo/failure.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>

#include <libsumo/libtraci.h>

namespace ergopark::sumo {
namespace {

// Set before the first begin(): how to reach SUMO. libtraci keeps one default connection per process.
struct TraciTarget {
  std::string binary;
  std::optional<std::string> connect;
};
TraciTarget traci_target;

// A server you started is listening already: a few tries (a second apart) are enough, and a closed
// port is reported in seconds, not after libtraci's default of 60.
constexpr int kConnectTries = 5;

void start_sumo(const std::vector<std::string>& options) {
  if (traci_target.connect) {
    const std::string& where = *traci_target.connect;
    const auto colon = where.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument("expected host:port, found '" + where + "'");
    try {
      libtraci::Simulation::init(std::stoi(where.substr(colon + 1)), kConnectTries, where.substr(0, colon));
    } catch (const std::exception&) {
      loop::throw_if_stop_requested();  // a Ctrl-C while it tried is a stop, not a failure
      // libtraci's own text after its last try is "send failed: Broken pipe", which misleads.
      throw std::runtime_error("cannot connect to " + where + " (" + std::to_string(kConnectTries) +
                               " tries, a second apart); is `sumo --remote-port " + where.substr(colon + 1) +
                               "` running there?");
    }
    libtraci::Simulation::load(options);
    return;
  }
  std::vector<std::string> command{traci_target.binary};
  command.insert(command.end(), options.begin(), options.end());
  libtraci::Simulation::start(command);
}

}  // namespace

constexpr bool kSubscribe = true;  // see traffic_api.inc
#define SUMO_API libtraci
#include "sumo/traffic_api.inc"
#undef SUMO_API

std::unique_ptr<Traffic> make_libtraci_traffic(std::string binary, std::optional<std::string> connect) {
  traci_target = TraciTarget{std::move(binary), std::move(connect)};
  return std::make_unique<ApiTraffic>();
}

}  // namespace ergopark::sumo
