#pragma once
// What a scenario says about its SUMO plant. Plain data, validated by the scenario loader.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::sumo {

// day_to_day: step k is one morning peak (the paper's k); SUMO starts each day afresh.
// within_day: one run is one day; the controllers update every control_period_s.
enum class TimeScale { day_to_day, within_day };
enum class DepartureProfile { uniform, triangular };
// What a suburb's authority feeds back: the vehicles parked there (occupancy), or, within a day, the
// commuters committed to it so far projected to the whole day, N x (chose j) / (departed): the
// end-of-day occupancy the morning is heading for, seen at decision time rather than a drive later, and
// with a constant reference (occupancy itself only accumulates over a morning).
enum class Feedback { occupancy, committed };

// A network folder (see networks/README.md, "Network folder format"): layout.json says where the net and
// the additional files are and names the parking areas of each location, the origin edges and the CBD edges.
struct NetworkLayout {
  std::filesystem::path directory;
  std::filesystem::path net_file;
  std::filesystem::path parking_file;                    // the parkingAreas (also in additional_files)
  std::vector<std::filesystem::path> additional_files;  // vehicle types, parking_file, then the others
  std::vector<std::filesystem::path> route_files;  // background traffic (buses)
  std::map<std::string, std::vector<std::string>> parking_areas;  // location -> parkingArea IDs
  std::map<std::string, int> capacities;                          // parkingArea ID -> spaces
  std::vector<std::string> origins;                                // home edges
  std::vector<int> origin_lanes;                                   // lanes of each home edge (from the net)
  std::vector<std::string> cbd_edges;
  // The additional files that hold <rerouter>s (left out in meso, which refuses them), and for each parking
  // area the areas its rerouter (the one on the area's edge) sends searchers to, in the rerouter's order.
  std::vector<std::filesystem::path> rerouter_files;
  std::map<std::string, std::vector<std::string>> search_alternatives;
  std::vector<std::string> bus_stops;  // every location's (layout.json bus_stops), where persons wait
  std::vector<std::string> bus_lines;  // the lines of the route files' buses
  // location -> the chargingStations over its parking areas (layout.json charging_stations): an electric
  // car parked there charges.
  std::map<std::string, std::vector<std::string>> charging_stations;
};

// SUMO's traffic model: microscopic (car following, lane changes; SUMO's rerouters search for parking) or
// mesoscopic (queues per edge segment, ~100x faster; ergopark searches for parking itself, see
// parking_search.hpp, since SUMO 1.15's meso has neither parking rerouters nor parking-area capacities).
enum class TrafficModel { micro, meso };

// How ergopark reaches SUMO: in-process libsumo (default) or libtraci.
struct Transport {
  bool traci = false;
  std::string binary = "sumo";         // with traci: sumo or sumo-gui
  std::optional<std::string> connect;  // host:port of a running `sumo --remote-port`
  double connect_timeout_s = 30.0;     // with connect: the longest wait for one of its answers
};

// A bus line's service as a scenario sets it (plant.bus_lines); what it leaves unset, the network's
// route files say.
struct BusService {
  std::optional<double> period_s;          // between departures of the line's flows
  std::optional<int> capacity_persons;     // of each of its buses (personCapacity)
};

struct SumoSettings {
  NetworkLayout network;
  TimeScale time_scale = TimeScale::day_to_day;
  TrafficModel model = TrafficModel::micro;
  // Day to day in micro: the first days run in meso (to let the controllers settle at meso's cost), the
  // rest in micro (to measure); every state a day leaves carries across the switch (model_on_day).
  std::size_t meso_days = 0;
  double step_length_s = 1.0;
  double peak_start_s = 0.0;
  double peak_duration_s = 3600.0;
  DepartureProfile profile = DepartureProfile::triangular;
  double day_end_s = 5400.0;          // a day ends here at the latest (or when every commuter parked)
  double control_period_s = 300.0;    // within_day only
  Feedback feedback = Feedback::occupancy;  // committed: within_day only
  double parking_duration_s = 36000.0;
  // A commuter who has searched this long since reaching its chosen (full) area gives up and leaves
  // the network: it parks outside the model. None: searches until the day ends, as SUMO 1.15 does.
  std::optional<double> search_limit_s;
  std::map<std::string, std::string> vehicle_types;  // class -> SUMO vType
  std::vector<std::string> sumo_options;             // passed through to SUMO
  Transport transport;
  // A day that takes longer than this in wall time fails its run (--max-day-wall-s): a SUMO day can
  // crawl for hours (parking search in a gridlock) with nothing to show for it. None: no limit.
  std::optional<double> max_day_wall_s;
  // Park-and-ride (docs/sumo-plants.md, "Persons"): every commuter is a SUMO person whose trip goes on from where
  // its car parked, on foot and by bus, to its destination in the City. Off: a trip ends at the car park.
  bool persons = false;
  std::map<std::string, BusService> bus_lines;  // line -> its service, for the lines the scenario sets
  // Park-and-charge with finite chargers (docs/sumo-plants.md, "Persons"): location -> its charge points
  // (plant.chargers). SUMO 1.15's chargingStation charges every car parked along it, so ergopark hands
  // out the chargers (charger_queue.hpp); a location not named charges every electric car, as SUMO does.
  std::map<std::string, int> chargers;
};

// Parking capacities from a day on (events: a car park closes, a suburb adds spaces): every parking
// area's roadsideCapacity from `step` until the next change.
struct CapacitiesFrom {
  std::size_t step = 0;
  std::map<std::string, int> capacities;  // parkingArea ID -> spaces
};


// When the peak's departures outrun what the home edges can insert (commuters are drawn to homes uniformly;
// a lane inserts about kInsertionsPerLaneHour): a sentence saying so, for `check` to warn; commuters would
// wait at home (metric.depart_delay_min) and the morning would stretch.
inline constexpr double kInsertionsPerLaneHour = 1400.0;  // measured: 1-lane 50 km/h edge, departSpeed max
std::optional<std::string> insertion_warning(const SumoSettings& settings, std::size_t drivers);

// The model day `day` runs in: meso for the first meso_days, `model` after.
TrafficModel model_on_day(const SumoSettings& settings, std::size_t day);

// Control steps in one within-day run: the day's length over the control period.
// Within a day: the first control period that starts at or after time_s (periods start at the peak's
// start, one every control_period_s), as a number (negative before the peak) for range checks.
double period_starting_at(const SumoSettings& settings, double time_s);
std::size_t periods_per_day(const SumoSettings& settings);

// Reads DIR/layout.json and the files it names (or their defaults). Throws std::runtime_error
// naming the file and what is wrong. `city`: the CBD's location (a scenario's `city:`), whose rerouters
// must keep their searchers in it.
NetworkLayout load_network_layout(const std::filesystem::path& directory, const std::string& city);

}  // namespace ergopark::sumo
