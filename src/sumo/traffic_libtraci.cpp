#include "sumo/traffic.hpp"

#include "io/atomic_write.hpp"
#include "loop/interrupt.hpp"
#include "sumo/failure.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <thread>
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
  double timeout_s = 0;  // with connect: Transport::connect_timeout_s
};
TraciTarget traci_target;

// A server you started is listening already: a few tries (a second apart) are enough, and a closed
// port is reported in seconds, not after libtraci's default of 60.
constexpr int kConnectTries = 5;

// The sockets this process has open, by descriptor (libtraci does not tell which one is its own).
std::set<int> open_sockets() {
  std::set<int> sockets;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd", error)) {
    std::error_code unreadable;
    if (std::filesystem::read_symlink(entry.path(), unreadable).string().rfind("socket:", 0) == 0)
      sockets.insert(std::stoi(entry.path().filename().string()));
  }
  return sockets;
}

// libtraci blocks in recv() until its server answers, and a server that accepted and says nothing (or
// sends noise that reads as a long message) never does. While libtraci talks to a server someone else
// started, a watcher thread shuts the connection's socket down, which ends the blocked read with an
// error libtraci throws: when the handshake (init, load) has had no answer for `timeout_s`, or a stop was
// asked for a second ago and is still not honoured (a step that answers sees the stop itself). Later
// reads are bounded by the same timeout (SO_RCVTIMEO, SO_SNDTIMEO).
class ConnectionWatch {
 public:
  ConnectionWatch(double timeout_s)
      : before_(open_sockets()),
        deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                          std::chrono::duration<double>(timeout_s))),
        thread_([this](std::stop_token stop) { watch(stop); }) {}
  ConnectionWatch(const ConnectionWatch&) = delete;
  ConnectionWatch& operator=(const ConnectionWatch&) = delete;

  // The handshake is over: from now on each read or write waits at most timeout_s.
  void answered(double timeout_s) {
    {
      const std::scoped_lock lock(mutex_);
      deadline_.reset();
    }
    timeval limit{};
    limit.tv_sec = static_cast<time_t>(timeout_s);
    limit.tv_usec = static_cast<suseconds_t>((timeout_s - static_cast<double>(limit.tv_sec)) * 1e6);
    for (int fd : own_sockets()) {
      ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &limit, sizeof limit);
      ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &limit, sizeof limit);
    }
  }
  bool timed_out() const { return timed_out_; }

 private:
  std::set<int> own_sockets() const {
    std::set<int> own;
    for (int fd : open_sockets())
      if (!before_.count(fd)) own.insert(fd);
    return own;
  }
  void watch(const std::stop_token& stop) {
    std::optional<std::chrono::steady_clock::time_point> stop_seen;
    while (!stop.stop_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const auto now = std::chrono::steady_clock::now();
      if (loop::stop_requested() && !stop_seen) stop_seen = now;
      bool expired = false;
      {
        const std::scoped_lock lock(mutex_);
        expired = deadline_ && now > *deadline_;
        if (expired) deadline_.reset();
      }
      if (expired) timed_out_ = true;
      if (expired || (stop_seen && now - *stop_seen > std::chrono::seconds(1))) {
        for (int fd : own_sockets()) ::shutdown(fd, SHUT_RDWR);
        stop_seen.reset();
      }
    }
  }

  const std::set<int> before_;
  std::mutex mutex_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  std::atomic<bool> timed_out_{false};
  std::jthread thread_;  // last: joined before the members it reads go
};

std::unique_ptr<ConnectionWatch> connection_watch;  // while connected to a server someone else started

void start_sumo(const std::vector<std::string>& options) {
  if (traci_target.connect) {
    const std::string& where = *traci_target.connect;
    const auto colon = where.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument("expected host:port, found '" + where + "'");
    const double timeout_s = traci_target.timeout_s;
    connection_watch.reset();
    connection_watch = std::make_unique<ConnectionWatch>(timeout_s);
    // A read the watch ended (ConnectionWatch) says why in its own words, not libtraci's.
    const auto no_answer = [&] {
      loop::throw_if_stop_requested();  // a Ctrl-C while it tried is a stop, not a failure
      if (connection_watch->timed_out())
        throw std::runtime_error(fmt::format("no answer from the SUMO at {} within {} s (--connect-timeout-s); is it a "
                                             "`sumo --remote-port {}` with no other client?",
                                             where, timeout_s, where.substr(colon + 1)));
    };
    try {
      libtraci::Simulation::init(std::stoi(where.substr(colon + 1)), kConnectTries, where.substr(0, colon));
    } catch (const std::exception&) {
      no_answer();
      // libtraci's own text after its last try is "send failed: Broken pipe", which misleads.
      throw std::runtime_error("cannot connect to " + where + " (" + std::to_string(kConnectTries) +
                               " tries, a second apart); is `sumo --remote-port " + where.substr(colon + 1) +
                               "` running there?");
    }
    try {
      libtraci::Simulation::load(options);
    } catch (const std::exception&) {
      no_answer();
      throw;
    }
    connection_watch->answered(timeout_s);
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

std::unique_ptr<Traffic> make_libtraci_traffic(std::string binary, std::optional<std::string> connect,
                                               double connect_timeout_s) {
  traci_target = TraciTarget{std::move(binary), std::move(connect), connect_timeout_s};
  return std::make_unique<ApiTraffic>();
}

}  // namespace ergopark::sumo
