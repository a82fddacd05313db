#pragma once
// The one door to SUMO. Everything ergopark asks of a traffic simulation goes through Traffic, with
// two transports behind it: libsumo (SUMO inside this process, fastest) and libtraci (a socket to a
// sumo or sumo-gui process, to watch a run or to use SUMO elsewhere). Only src/sumo/ includes
// <libsumo/...>. SUMO failures surface as SumoError.
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ergopark::sumo {

class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EdgeLoad {
  int vehicles = 0;           // on the edge in the last step
  double mean_speed_m_s = 0;  // of those vehicles (the edge's speed limit if empty)
  int halting = 0;            // slower than 0.1 m/s
};

// A place on the network: an edge and a position along it (m).
struct Place {
  std::string edge;
  double pos_m = 0.0;
};

// A bus in service now: who rides it, and the bus stop it stands at ("" between stops).
struct BusState {
  int persons = 0;
  std::string at_stop;
};

class Traffic {
 public:
  virtual ~Traffic() = default;

  // A fresh simulation with these SUMO options (no binary name): the first call starts SUMO, later
  // calls reload it, so each day starts afresh. Should SUMO fail before the next begin, the options and
  // what it printed are kept in `messages_log` (empty: a fresh ergopark-sumo-XXXXXX.log in TMPDIR), which
  // the SumoError names.
  virtual void begin(const std::vector<std::string>& options, const std::filesystem::path& messages_log) = 0;
  // Ends the simulation, flushing SUMO's own outputs. Safe to call when not running.
  virtual void end() = 0;

  virtual void step() = 0;  // one simulation step
  virtual double time_s() = 0;

  virtual std::vector<std::string> route(const std::string& from_edge, const std::string& to_edge) = 0;
  virtual void add_route(const std::string& id, const std::vector<std::string>& edges) = 0;
  // Inserts a vehicle now on `route_id` that parks in `parking_area` for `duration_s`.
  virtual void add_parking_vehicle(const std::string& id, const std::string& route_id, const std::string& type,
                                   const std::string& parking_area, double duration_s) = 0;

  // Takes a vehicle out of the simulation now (a commuter who gave up the search).
  virtual void remove(const std::string& vehicle) = 0;

  virtual std::vector<std::string> parking_started() = 0;   // vehicles that began parking this step
  virtual int teleports_started() = 0;                        // this step
  virtual std::vector<std::string> arrived() = 0;             // vehicles that left the network this step
  virtual std::string road(const std::string& vehicle) = 0;   // current edge
  virtual std::string next_parking_area(const std::string& vehicle) = 0;  // "" when none
  virtual double time_loss_s(const std::string& vehicle) = 0;
  virtual double co2_mg_per_s(const std::string& vehicle) = 0;
  virtual double fuel_per_s(const std::string& vehicle) = 0;  // SUMO 1.15: mg/s; both 0 while teleporting

  virtual int parked(const std::string& parking_area) = 0;
  virtual int capacity(const std::string& parking_area) = 0;
  virtual std::string parking_area_edge(const std::string& parking_area) = 0;
  virtual EdgeLoad edge_load(const std::string& edge) = 0;

  // For ergopark's own parking search (meso, parking_search.hpp): the road distance of SUMO's fastest route between two edges (both included).
  virtual double distance_m(const std::string& from_edge, const std::string& to_edge) = 0;
  // The least time a car could take to cross `edge` (its length over its fastest lane's speed limit,
  // before the car's speed factor), and a car's speed factor (its multiple of the speed limits).
  virtual double free_flow_s(const std::string& edge) = 0;
  virtual double speed_factor(const std::string& vehicle) = 0;

  // Persons, the buses they ride and the batteries of electric cars (park-and-ride, park-and-charge).
  // Where a parked car stands (SUMO keeps a parked car off its lane: its position, mapped back to the road).
  virtual Place parked_place(const std::string& vehicle) = 0;
  // A person appears now at `from` and goes to the middle of `to_edge` on foot and by public transport,
  // the stages SUMO's intermodal router finds (walking only where that is quicker). False, and no person,
  // when it finds none (a real net's walkable streets need not all join up).
  virtual bool add_person_trip(const std::string& person, const Place& from, const std::string& to_edge) = 0;
  virtual std::vector<std::string> persons_arrived() = 0;  // this step
  virtual int waiting_at(const std::string& bus_stop) = 0;  // persons waiting there now
  virtual std::vector<std::string> departed() = 0;          // vehicles inserted this step
  virtual std::string line(const std::string& vehicle) = 0;  // its public transport line, "" for none
  virtual int person_capacity(const std::string& vehicle) = 0;
  virtual BusState bus_state(const std::string& bus) = 0;
  virtual bool has_battery(const std::string& vehicle) = 0;  // SUMO's battery device
  virtual double battery_wh(const std::string& vehicle) = 0;  // its charge now
  // Its battery's capacity (maximumBatteryCapacity): SUMO charges it no further. Finite chargers set it to
  // the charge of a car that waits for a charger (charging.hpp).
  virtual double battery_capacity_wh(const std::string& vehicle) = 0;
  virtual void set_battery_capacity_wh(const std::string& vehicle, double wh) = 0;
};

// SUMO inside this process. libsumo holds one simulation per process: make one at a time.
std::unique_ptr<Traffic> make_libsumo_traffic();

// libtraci: with `connect` ("host:port") attaches to a running `sumo --remote-port`, waiting at most
// connect_timeout_s for each of its answers (then std::runtime_error, a SUMO failure); otherwise starts
// `binary` (sumo or sumo-gui) itself.
std::unique_ptr<Traffic> make_libtraci_traffic(std::string binary, std::optional<std::string> connect,
                                               double connect_timeout_s);

}  // namespace ergopark::sumo
