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

#include <libsumo/libsumo.h>

namespace ergopark::sumo {
namespace {

void start_sumo(const std::vector<std::string>& options) {
  std::vector<std::string> command{"sumo"};
  command.insert(command.end(), options.begin(), options.end());
  libsumo::Simulation::start(command);
}

}  // namespace

constexpr bool kSubscribe = false;  // see traffic_api.inc
#define SUMO_API libsumo
#include "sumo/traffic_api.inc"
#undef SUMO_API

std::unique_ptr<Traffic> make_libsumo_traffic() { return std::make_unique<ApiTraffic>(); }

}  // namespace ergopark::sumo
