#pragma once
// The drivers in a real traffic network: a Plant over SUMO (through Traffic, the one door to SUMO).
//
// Each commuter of the run's population has a home (an origin edge, drawn once per run) and departs
// at a time drawn each day from the demand profile. At departure it samples its location from the logit
// at the incentives in force (on step 0 from the run's random initial probabilities, as in the paper),
// picks one of that location's parking areas in proportion to capacity, and drives there to park. A
// driver who finds the area full searches, through SUMO's parking rerouters (micro) or by the same rule
// in ergopark (meso, parking_search.hpp). What is fed back is realised: occupancy y_l = vehicles parked
// in location l's areas as SUMO reports them (meso: as ergopark counts them).
//
// day_to_day: step k is one morning peak, SUMO reloaded afresh; y[k] at the end of the day.
// within_day: a run is one day; step k covers [k, k+1) x control_period_s; y at the period's end.
// What is fed back is y, or with `feedback: committed` the choices of the commuters departed so far,
// projected to the day (see Feedback).
//
// Metrics (per step: the day, or the period), defined in docs/sumo-plants.md "Congestion metrics".
#include "choice/population.hpp"
#include "loop/plant.hpp"
#include "sumo/charging.hpp"
#include "sumo/onward_trips.hpp"
#include "sumo/parking_search.hpp"
#include "sumo/settings.hpp"
#include "sumo/step_totals.hpp"
#include "sumo/traffic.hpp"

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <string>
#include <vector>

namespace ergopark::sumo {

class SumoPlant final : public loop::Plant {
 public:
  // outputs: where SUMO's own outputs go (run<r>/day<k>/ or run<r>/), or none.
  // class_changes (events, day_to_day only) replace the classes' tastes from their day on; the number
  // of commuters per class stays, since homes are drawn once per run.
  // capacity_changes (day_to_day) load a copy of the network's parking.add.xml with the areas'
  // roadsideCapacity rewritten, from their day on (commuters then pick areas by the new capacities).
  SumoPlant(SumoSettings settings, std::vector<std::string> suburbs, std::string city,
            std::vector<choice::DriverClass> classes, std::optional<std::filesystem::path> outputs,
            std::vector<choice::ClassesFrom> class_changes = {}, std::vector<CapacitiesFrom> capacity_changes = {});
  ~SumoPlant() override;

  void start_run(std::uint64_t run, random::Rng& rng) override;
  void step(std::size_t k, std::span<const double> offer, random::Rng& rng,
            const loop::PlantOutput& out) override;
  // Occupancy, or with Feedback::committed the day's committed choices projected to all its commuters.
  void measure(const loop::PlantOutput& out, std::span<double> measured) const override;

 private:
  struct Commuter {
    std::size_t driver = 0;
    std::size_t home = 0;  // index into origins
    double depart_s = 0.0;
    std::size_t chosen_location = 0;
    std::string chosen_area;
    std::string target_area;   // where it drives to park now (meso: the search moves it on)
    std::string approach_edge;  // meso: the edge before target_area's on its route, where it claims a space
    bool claimed = false;       // meso: holds a space in target_area
    const std::vector<std::string>* driving = nullptr;  // meso: the route of its vehicle now
    double watch_from_s = 0.0;  // meso: it cannot reach approach_edge sooner, so its road is not asked before
    // meso: found every area full; no longer watched in SUMO (it stops at its full area, uncounted),
    // searching on in ergopark's books until it gives up or the day ends (cruising, if in the City)
    bool off_road = false;
    double enter_s = -1.0;       // meso: queued at its area's entrance, in then (infinity: gives up first)
    std::string vehicle;       // SUMO ID, set at departure
    std::string route;         // SUMO route ID, set at departure
    double reached_target_s = -1.0;  // when it first reached its chosen area's edge
    double gave_up_s = -1.0;         // when it gave up searching (left the network)
    bool parked = false;
    bool en_route = false;
    bool inserted = false;  // on the road (SUMO inserted it)
  };

  // The classes in force from step k (day-to-day: a day; within a day: a control period), if they change.
  void change_classes(std::size_t k);
  void begin_day(std::size_t day, random::Rng& rng);
  void depart(Commuter& c, std::size_t k, std::span<const double> offer, random::Rng& rng, StepTotals& totals);
  void advance_until(double end_s, std::size_t k, std::span<const double> offer, random::Rng& rng,
                     StepTotals& totals);
  void observe(double dt, StepTotals& totals);
  void give_up(Commuter& c, double now, StepTotals& totals);  // settings_.search_limit_s reached
  void count_parked(Commuter& c, const std::string& area, double now, StepTotals& totals);
  void count_trip(const Commuter& c, double now, StepTotals& totals);
  void count_failed(const Commuter& c, double now, StepTotals& totals);  // it will not park today  // a trip ends: parked, given up, off the net or the day over
  // Meso: ergopark's parking search for a commuter now on `road` (see the definition).
  void search_step(Commuter& c, const std::string& road, double now);
  // Meso: a commuter who found its area full drives on, to the nearest area with room if any.
  void drive_on(Commuter& c);
  // Meso: the earliest the commuter, on `road` now, could enter its approach edge.
  double earliest_at_approach(const Commuter& c, const std::string& road, double now);
  // day_over: the day ends with this step, so commuters not parked by now failed to park.
  void finish_step(std::span<const double> offer, StepTotals& totals, const loop::PlantOutput& out, bool day_over);
  // When SUMO gets the commuter: the first step at or after its departure (SUMO's own departure time).
  double added_s(const Commuter& c) const;
  // How long the commuter waited for insertion if it entered (or still waits) at `entered_s`, in whole
  // steps: both times are on SUMO's step grid, so their double difference is a multiple of the step but
  // for rounding residue, which would otherwise read as a tiny delay where nothing waited.
  double insertion_wait_s(const Commuter& c, double entered_s) const;
  std::vector<std::string> day_options(std::size_t day, std::uint64_t sumo_seed) const;
  std::filesystem::path day_directory(std::size_t day) const;
  // The day's commuters as plain SUMO demand (fixed routes and parking stops), to replay the day in
  // sumo or sumo-gui without ergopark, and as the floor of the overhead benchmark.
  void write_demand(std::size_t day) const;
  // Gives a finished day's SUMO outputs their final names, once SUMO has closed them (at the next
  // day's begin, or the plant's end); a day cut short keeps them under their unfinished names.
  void publish_outputs();
  std::optional<std::filesystem::path> closing_outputs_;  // the finished day whose outputs SUMO holds open
  std::size_t day_ = 0;
  std::chrono::steady_clock::time_point day_wall_start_;  // when begin_day began, for max_day_wall_s
  void check_day_wall_time() const;  // throws SumoError once the day has taken max_day_wall_s

  SumoSettings settings_;
  std::vector<std::string> locations_;  // suburbs then city
  std::vector<choice::DriverClass> classes_;
  std::vector<choice::ClassesFrom> class_changes_;
  std::vector<CapacitiesFrom> capacity_changes_;
  std::map<std::string, int> capacities_;                 // in force today
  std::vector<std::filesystem::path> additional_files_;   // in force today
  std::optional<std::filesystem::path> scratch_;          // a private directory for rewritten files
  void apply_capacities(const CapacitiesFrom& change);
  void apply_bus_service();                // the scenario's bus_lines into the route files, once per plant
  std::filesystem::path scratch_directory();  // private, removed with the plant
  std::optional<random::Rng> taste_rng_;  // the run's taste draws, replayed when classes change
  std::optional<std::filesystem::path> outputs_;
  std::unique_ptr<Traffic> traffic_;
  MetricShape metric_shape_;  // which metrics this plant reports
  OnwardTrips onward_;        // from the car park on: persons, buses
  ParkAndCharge charging_;    // electric cars at the charging stations
  std::optional<choice::Population> population_;
  std::optional<choice::Learning> learning_;  // measured attributes, learned day to day
  std::vector<double> initial_probabilities_;
  std::vector<std::size_t> homes_;  // per driver
  std::map<std::string, std::string> area_edge_;
  std::optional<ParkingSearch> search_;  // meso only: ergopark counts parked cars and searches
  std::map<std::string, std::size_t> area_location_;
  std::map<std::pair<std::size_t, std::string>, std::string> route_ids_;  // (home, area) -> route, today
  std::map<std::string, std::vector<std::string>> route_edges_;           // route -> edges, this run
  std::optional<TrafficModel> routes_model_;                              // the model route_edges_ were found in
  std::unordered_map<std::string, double> free_flow_s_;                   // edge -> Traffic::free_flow_s (the network's)
  std::vector<Commuter> commuters_;  // sorted by departure
  std::size_t next_departure_ = 0;
  std::unordered_map<std::string, std::size_t> vehicle_index_;  // SUMO vehicle ID -> commuters_ index
  std::vector<std::size_t> en_route_;  // indices into commuters_
  std::uint64_t run_ = 0;
  std::uint64_t sumo_seed_ = 0;
  std::size_t observed_steps_ = 0;
};

}  // namespace ergopark::sumo
