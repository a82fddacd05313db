// The Traffic interface over one SUMO client API. Included by traffic_libsumo.cpp with SUMO_API =
// libsumo and by traffic_libtraci.cpp with SUMO_API = libtraci: the two transports share their C++
// API (the same static classes in different namespaces), so one text serves both.
// Expects: loop/interrupt.hpp, SUMO_API, a function `void start_sumo(const std::vector<std::string>& options)` in the
// including file that starts the simulation on the first begin(), and `constexpr bool kSubscribe`: whether
// what the plant polls every step comes by subscription (libtraci: one round trip per step instead of one
// per value, ~40 us each) or is read directly (libsumo: a direct read costs less than building the
// subscription results).

namespace {

// SUMO reports the cause of a failure on its standard error, not in the exception ("Process Error").
// While a Traffic exists, this process's stderr goes to a file of its own (SUMO's chatter stays off the
// terminal), and a failure's message quotes SUMO's own lines from it (sumo/failure.hpp), the day's
// options and messages kept in a log file of their own. The file is created by
// mkstemp (O_EXCL: no planted name or symlink is followed) in a directory of mode 0700 from mkdtemp, and
// both are unlinked at once: the open descriptor is the only way to the file, and a worker that crashes
// or is killed leaves nothing behind. A crash (or an abort: an assertion, std::terminate) while
// capturing would take the process's last words with the file, so a fatal signal first copies the
// file's tail to the stderr it replaced.
class StderrCapture {
 public:
  StderrCapture() {
    std::string dir = (std::filesystem::temp_directory_path() / "ergopark-sumo-XXXXXX").string();
    if (::mkdtemp(dir.data()) == nullptr) return;  // SUMO's messages then stay on stderr
    std::string file = dir + "/stderr-XXXXXX";
    fd_ = ::mkstemp(file.data());
    if (fd_ >= 0) ::unlink(file.c_str());
    ::rmdir(dir.c_str());
    if (fd_ < 0) return;
    std::fflush(stderr);
    saved_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
    ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
    ::dup2(fd_, STDERR_FILENO);
    active_fd_ = fd_;
    active_saved_ = saved_;
    struct sigaction pass_on {};
    pass_on.sa_handler = pass_on_and_die;
    pass_on.sa_flags = static_cast<int>(SA_RESETHAND | SA_NODEFER);  // glibc's are unsigned
    for (std::size_t i = 0; i < std::size(kFatal); ++i) ::sigaction(kFatal[i], &pass_on, &previous_[i]);
  }
  ~StderrCapture() {
    if (saved_ >= 0)
      for (std::size_t i = 0; i < std::size(kFatal); ++i) ::sigaction(kFatal[i], &previous_[i], nullptr);
    active_fd_ = -1;
    active_saved_ = -1;
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
    if (fd_ >= 0) ::close(fd_);
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  // Everything printed from byte `from` on, and how much has been printed (where the next day starts).
  std::string text(off_t from) const {
    std::cerr.flush();
    std::fflush(stderr);
    std::string all;
    char buffer[4096];
    for (off_t at = from;;) {
      const ssize_t n = fd_ < 0 ? 0 : ::pread(fd_, buffer, sizeof buffer, at);
      if (n <= 0) break;
      all.append(buffer, static_cast<std::size_t>(n));
      at += n;
    }
    return all;
  }
  off_t size() const {
    std::cerr.flush();
    std::fflush(stderr);
    struct stat file {};
    return fd_ >= 0 && ::fstat(fd_, &file) == 0 ? file.st_size : 0;
  }

 private:
  static constexpr int kFatal[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
  // What the handler needs, as plain ints (one Traffic, hence one capture, per process).
  static inline volatile int active_fd_ = -1, active_saved_ = -1;
  // Async-signal-safe only: fstat, pread, write; SA_RESETHAND put back the default action for raise.
  static void pass_on_and_die(int sig) {
    struct stat file {};
    if (active_fd_ >= 0 && ::fstat(active_fd_, &file) == 0) {
      char tail[4096];
      const off_t at = file.st_size > static_cast<off_t>(sizeof tail) ? file.st_size - static_cast<off_t>(sizeof tail) : 0;
      const ssize_t n = ::pread(active_fd_, tail, sizeof tail, at);
      if (n > 0 && ::write(active_saved_, tail, static_cast<std::size_t>(n)) < 0) {
        // nowhere left to say it
      }
    }
    ::raise(sig);
  }

  int fd_ = -1;     // the capture file
  int saved_ = -1;  // the stderr it replaced
  struct sigaction previous_[std::size(kFatal)] {};
};

// SUMO answers INVALID_DOUBLE_VALUE (-2^30) for a vehicle off the road (teleporting): it emits
// nothing, and summing that value gave negative CO2 per day.
double emission(double rate) { return rate < 0.0 ? 0.0 : rate; }

// The subscribed value of `variable` among `results`, if it is there (a subscription made this step
// answers at once; a reload drops them all), of SUMO's type for it.
template <class Value>
const Value* subscribed(const libsumo::TraCIResults& results, int variable) {
  const auto it = results.find(variable);
  return it == results.end() ? nullptr : dynamic_cast<const Value*>(it->second.get());
}

// What the plant reads every step, by SUMO variable: the simulation's, each commuter's, each CBD edge's.
const std::vector<int> kSimulationVariables{libsumo::VAR_TIME, libsumo::VAR_PARKING_STARTING_VEHICLES_IDS,
                                            libsumo::VAR_ARRIVED_VEHICLES_IDS,
                                            libsumo::VAR_TELEPORT_STARTING_VEHICLES_NUMBER};
const std::vector<int> kVehicleVariables{libsumo::VAR_ROAD_ID, libsumo::VAR_CO2EMISSION, libsumo::VAR_FUELCONSUMPTION};
const std::vector<int> kEdgeVariables{libsumo::LAST_STEP_VEHICLE_NUMBER, libsumo::LAST_STEP_MEAN_SPEED,
                                      libsumo::LAST_STEP_VEHICLE_HALTING_NUMBER};

class ApiTraffic : public Traffic {
 public:
  ~ApiTraffic() override { end(); }

  void begin(const std::vector<std::string>& options, const std::filesystem::path& messages_log) override {
    printed_from_ = capture_.size();
    options_ = options;
    messages_log_ = messages_log;
    guarded("start", [&] {
      if (running_) {
        SUMO_API::Simulation::load(options);
      } else {
        start_sumo(options);
        running_ = true;
      }
      subscribed_edges_.clear();  // a load ends every subscription
      subscribed_vehicles_.clear();
      if constexpr (kSubscribe) SUMO_API::Simulation::subscribe(kSimulationVariables);
    });
  }

  void end() override {
    if (!running_) return;
    running_ = false;
    try {
      SUMO_API::Simulation::close();
    } catch (const std::exception&) {
      // Closing a simulation that already failed: nothing left to flush.
    }
  }

  void step() override { guarded("step", [] { SUMO_API::Simulation::step(); }); }
  double time_s() override {
    return guarded("time", [] {
      if constexpr (kSubscribe)
        if (const auto* t = subscribed<libsumo::TraCIDouble>(SUMO_API::Simulation::getSubscriptionResults(), libsumo::VAR_TIME))
          return t->value;
      return SUMO_API::Simulation::getTime();
    });
  }

  std::vector<std::string> route(const std::string& from_edge, const std::string& to_edge) override {
    return guarded("route", [&] { return SUMO_API::Simulation::findRoute(from_edge, to_edge).edges; });
  }
  void add_route(const std::string& id, const std::vector<std::string>& edges) override {
    guarded("add route", [&] { SUMO_API::Route::add(id, edges); });
  }
  void add_parking_vehicle(const std::string& id, const std::string& route_id, const std::string& type,
                           const std::string& parking_area, double duration_s) override {
    guarded("add vehicle", [&] {
      // Route files default to the best lane at full speed; Vehicle::add defaults do not.
      SUMO_API::Vehicle::add(id, route_id, type, "now", "best", "base", "max");
      SUMO_API::Vehicle::setStop(id, parking_area, 1.0, 0, duration_s,
                                 libsumo::STOP_PARKING | libsumo::STOP_PARKING_AREA);
      if constexpr (kSubscribe) {
        SUMO_API::Vehicle::subscribe(id, kVehicleVariables);  // answered while pending too
        subscribed_vehicles_.insert(id);
      }
    });
  }

  void remove(const std::string& vehicle) override {
    guarded("vehicle", [&] { SUMO_API::Vehicle::remove(vehicle, libsumo::REMOVE_VAPORIZED); });
  }

  std::vector<std::string> parking_started() override {
    return guarded("events", [this] {
      if constexpr (kSubscribe)
        if (const auto* ids = subscribed<libsumo::TraCIStringList>(SUMO_API::Simulation::getSubscriptionResults(),
                                                                    libsumo::VAR_PARKING_STARTING_VEHICLES_IDS)) {
          // A parked car's road and emissions are read no more: SUMO would send them every step all day.
          for (const std::string& v : ids->value)
            if (subscribed_vehicles_.erase(v)) SUMO_API::Vehicle::unsubscribe(v);
          return ids->value;
        }
      return SUMO_API::Simulation::getParkingStartingVehiclesIDList();
    });
  }
  int teleports_started() override {
    return guarded("events", [] {
      if constexpr (kSubscribe)
        if (const auto* n = subscribed<libsumo::TraCIInt>(SUMO_API::Simulation::getSubscriptionResults(),
                                                          libsumo::VAR_TELEPORT_STARTING_VEHICLES_NUMBER))
          return n->value;
      return SUMO_API::Simulation::getStartingTeleportNumber();
    });
  }
  std::vector<std::string> arrived() override {
    return guarded("events", [] {
      if constexpr (kSubscribe)
        if (const auto* ids = subscribed<libsumo::TraCIStringList>(SUMO_API::Simulation::getSubscriptionResults(),
                                                                    libsumo::VAR_ARRIVED_VEHICLES_IDS))
          return ids->value;
      return SUMO_API::Simulation::getArrivedIDList();
    });
  }
  std::string road(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      if constexpr (kSubscribe)
        if (const auto* r = subscribed<libsumo::TraCIString>(SUMO_API::Vehicle::getSubscriptionResults(vehicle), libsumo::VAR_ROAD_ID))
          return r->value;
      return SUMO_API::Vehicle::getRoadID(vehicle);
    });
  }
  std::string next_parking_area(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      const auto stops = SUMO_API::Vehicle::getStops(vehicle, 1);
      return stops.empty() ? std::string() : stops.front().stoppingPlaceID;
    });
  }
  double time_loss_s(const std::string& vehicle) override {
    return guarded("vehicle", [&] { return SUMO_API::Vehicle::getTimeLoss(vehicle); });
  }
  double co2_mg_per_s(const std::string& vehicle) override {
    return emission(guarded("vehicle", [&] {
      if constexpr (kSubscribe)
        if (const auto* r = subscribed<libsumo::TraCIDouble>(SUMO_API::Vehicle::getSubscriptionResults(vehicle), libsumo::VAR_CO2EMISSION))
          return r->value;
      return SUMO_API::Vehicle::getCO2Emission(vehicle);
    }));
  }
  double fuel_per_s(const std::string& vehicle) override {
    return emission(guarded("vehicle", [&] {
      if constexpr (kSubscribe)
        if (const auto* r = subscribed<libsumo::TraCIDouble>(SUMO_API::Vehicle::getSubscriptionResults(vehicle), libsumo::VAR_FUELCONSUMPTION))
          return r->value;
      return SUMO_API::Vehicle::getFuelConsumption(vehicle);
    }));
  }

  int parked(const std::string& parking_area) override {
    return guarded("parking area", [&] { return SUMO_API::ParkingArea::getVehicleCount(parking_area); });
  }
  int capacity(const std::string& parking_area) override {
    return guarded("parking area", [&] {
      return std::stoi(SUMO_API::Simulation::getParameter(parking_area, "parkingArea.capacity"));
    });
  }
  std::string parking_area_edge(const std::string& parking_area) override {
    return guarded("parking area", [&] {
      return SUMO_API::Lane::getEdgeID(SUMO_API::ParkingArea::getLaneID(parking_area));
    });
  }
  EdgeLoad edge_load(const std::string& edge) override {
    return guarded("edge", [&] {
      if constexpr (kSubscribe) {
        // Subscribed on first use in a simulation; the subscription answers at once.
        if (subscribed_edges_.insert(edge).second) SUMO_API::Edge::subscribe(edge, kEdgeVariables);
        const libsumo::TraCIResults results = SUMO_API::Edge::getSubscriptionResults(edge);
        const auto* vehicles = subscribed<libsumo::TraCIInt>(results, libsumo::LAST_STEP_VEHICLE_NUMBER);
        const auto* speed = subscribed<libsumo::TraCIDouble>(results, libsumo::LAST_STEP_MEAN_SPEED);
        const auto* halting = subscribed<libsumo::TraCIInt>(results, libsumo::LAST_STEP_VEHICLE_HALTING_NUMBER);
        if (vehicles && speed && halting) return EdgeLoad{vehicles->value, speed->value, halting->value};
      }
      return EdgeLoad{SUMO_API::Edge::getLastStepVehicleNumber(edge), SUMO_API::Edge::getLastStepMeanSpeed(edge),
                      SUMO_API::Edge::getLastStepHaltingNumber(edge)};
    });
  }

  double distance_m(const std::string& from_edge, const std::string& to_edge) override {
    return guarded("route", [&] { return SUMO_API::Simulation::findRoute(from_edge, to_edge).length; });
  }
  double free_flow_s(const std::string& edge) override {
    return guarded("edge", [&] {
      double fastest = 0.0;
      for (int i = 0, n = SUMO_API::Edge::getLaneNumber(edge); i < n; ++i)
        fastest = std::max(fastest, SUMO_API::Lane::getMaxSpeed(edge + "_" + std::to_string(i)));
      return SUMO_API::Lane::getLength(edge + "_0") / fastest;
    });
  }
  double speed_factor(const std::string& vehicle) override {
    return guarded("vehicle", [&] { return SUMO_API::Vehicle::getSpeedFactor(vehicle); });
  }

  Place parked_place(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      const libsumo::TraCIPosition xy = SUMO_API::Vehicle::getPosition(vehicle);
      const libsumo::TraCIRoadPosition road = SUMO_API::Simulation::convertRoad(xy.x, xy.y, false, "ignoring");
      return Place{road.edgeID, road.pos};
    });
  }
  bool add_person_trip(const std::string& person, const Place& from, const std::string& to_edge) override {
    return guarded("person", [&] {
      const auto stages = SUMO_API::Simulation::findIntermodalRoute(from.edge, to_edge, "public", SUMO_API::Simulation::getTime(),
                                                                    0, -1.0, -1.0, from.pos_m);
      if (stages.empty()) return false;
      SUMO_API::Person::add(person, from.edge, from.pos_m);
      // Walks and rides appended as such (SUMO 1.15's router gives a ride's arrivalPos as its length,
      // which the next walk would start from); a ride ends at its stop, a walk where the router said.
      for (const auto& s : stages) {
        if (s.type == libsumo::STAGE_DRIVING) SUMO_API::Person::appendDrivingStage(person, s.edges.back(), s.line, s.destStop);
        else SUMO_API::Person::appendWalkingStage(person, s.edges, s.arrivalPos, -1.0, -1.0, s.destStop);
      }
      return true;
    });
  }
  std::vector<std::string> persons_arrived() override {
    return guarded("events", [] { return SUMO_API::Simulation::getArrivedPersonIDList(); });
  }
  int waiting_at(const std::string& bus_stop) override {
    return guarded("bus stop", [&] { return SUMO_API::BusStop::getPersonCount(bus_stop); });
  }
  std::vector<std::string> departed() override {
    return guarded("events", [] { return SUMO_API::Simulation::getDepartedIDList(); });
  }
  std::string line(const std::string& vehicle) override {
    return guarded("vehicle", [&] { return SUMO_API::Vehicle::getLine(vehicle); });
  }
  int person_capacity(const std::string& vehicle) override {
    return guarded("vehicle", [&] { return SUMO_API::VehicleType::getPersonCapacity(SUMO_API::Vehicle::getTypeID(vehicle)); });
  }
  BusState bus_state(const std::string& bus) override {
    return guarded("vehicle", [&] {
      BusState state{SUMO_API::Vehicle::getPersonNumber(bus), ""};
      // getStopState is 1 (stopped) + 2 x the stop's flags: at a bus stop, 2 x STOP_BUS_STOP (checked in 1.15).
      if (SUMO_API::Vehicle::getStopState(bus) & (2 * libsumo::STOP_BUS_STOP)) state.at_stop = SUMO_API::Vehicle::getStops(bus, 1).front().stoppingPlaceID;
      return state;
    });
  }
  bool has_battery(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      return SUMO_API::VehicleType::getParameter(SUMO_API::Vehicle::getTypeID(vehicle), "has.battery.device") == "true";
    });
  }
  double battery_wh(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      return std::stod(SUMO_API::Vehicle::getParameter(vehicle, "device.battery.actualBatteryCapacity"));
    });
  }
  double battery_capacity_wh(const std::string& vehicle) override {
    return guarded("vehicle", [&] {
      return std::stod(SUMO_API::Vehicle::getParameter(vehicle, "device.battery.maximumBatteryCapacity"));
    });
  }
  void set_battery_capacity_wh(const std::string& vehicle, double wh) override {
    guarded("vehicle", [&] {
      SUMO_API::Vehicle::setParameter(vehicle, "device.battery.maximumBatteryCapacity", std::to_string(wh));
    });
  }

 private:
  template <class F>
  auto guarded(const char* what, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const loop::Interrupted&) {
      throw;  // a stop asked for while SUMO was busy (libtraci still connecting), not SUMO's failure
    } catch (const std::exception& e) {
      // After a failure the simulation (or the connection to it) is in no state to be closed: a
      // libtraci close on a dead server blocks.
      running_ = false;
      const std::string printed = capture_.text(printed_from_);
      throw SumoError(std::string("SUMO ") + what + ": " + failure_message(printed, e.what(), keep_log(printed)));
    }
  }

  // The day's options and what SUMO printed, in messages_log_ (as every output: io::write_atomically) or
  // else a file of its own in TMPDIR that stays (mkstemps: O_EXCL, a fresh name); "" if it cannot be written.
  std::string keep_log(const std::string& printed) const {
    std::string text = "sumo";
    for (const auto& o : options_) text += " " + o;
    text += "\n" + printed;
    if (!messages_log_.empty()) {
      try {
        io::write_atomically(messages_log_, text);
        return messages_log_.string();
      } catch (const std::exception&) {
        return "";  // the failure's message is what matters; without its log it still says SUMO's words
      }
    }
    std::string path = (std::filesystem::temp_directory_path() / "ergopark-sumo-XXXXXX.log").string();
    const int fd = ::mkstemps(path.data(), 4);
    if (fd < 0) return "";
    const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    ::close(fd);
    return written ? path : "";
  }

  StderrCapture capture_;
  off_t printed_from_ = 0;            // where the day's messages begin in the capture
  std::vector<std::string> options_;  // the day's, for the log of a failure
  std::filesystem::path messages_log_;
  bool running_ = false;
  std::set<std::string> subscribed_edges_;     // kSubscribe: edges subscribed in this simulation
  std::set<std::string> subscribed_vehicles_;  // kSubscribe: commuters subscribed and not parked yet
};

}  // namespace
