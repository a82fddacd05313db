// The SUMO plant on networks/small (label "sumo"). libsumo holds one simulation per process, and
// ctest runs every test case below in a process of its own.
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"
#include "sumo/sumo_plant.hpp"
#include "sumo/traffic.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <cmath>
#include <set>
#include <sstream>

namespace ergopark {
namespace {

namespace fs = std::filesystem;

scenario::Scenario small() { return scenario::load_scenario(test_support::source_path("scenarios/small.yaml")); }

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = test_support::scratch_path("ergopark_sumo_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Occupancy through another SUMO API than the plant's (it counts ParkingArea::getVehicleCount).
double sumo_occupancy(const std::vector<std::string>& areas) {
  double total = 0.0;
  for (const auto& a : areas) total += std::stod(libsumo::Simulation::getParameter(a, "parkingArea.occupancy"));
  return total;
}

struct Day {
  std::vector<double> row;
  std::span<double> occupancy, choices, metrics;
};

using SettingsEdit = std::function<void(sumo::SumoSettings&)>;

sumo::SumoSettings edited(sumo::SumoSettings settings, const SettingsEdit& edit) {
  if (edit) edit(settings);
  return settings;
}

// The scenario's signals for a plant with these settings (edited ones report other metrics).
loop::SignalLayout layout_for(const scenario::Scenario& s, const sumo::SumoSettings& settings) {
  return s.signal_layout(sumo::metric_names(sumo::metric_shape(settings, s.signal_layout().locations())));
}

class SmallPlant : public ::testing::Test {
 protected:
  explicit SmallPlant(const SettingsEdit& edit = {})
      : s(small()), plant_settings(edited(*s.sumo, edit)), layout(layout_for(s, plant_settings)),
        plant(plant_settings, s.suburb_names(), s.city, s.classes, out) {}

  Day run_day(std::size_t k, std::vector<double> incentive) {
    Day d{std::vector<double>(layout.size(), 0.0), {}, {}, {}};
    d.occupancy = layout.occupancy(d.row);
    d.choices = layout.choices(d.row);
    d.metrics = layout.metrics(d.row);
    plant.step(k, incentive, rng, loop::PlantOutput{d.occupancy, d.choices, d.metrics});
    return d;
  }
  double metric(const Day& d, const std::string& name) const {
    const auto& names = layout.metrics();
    return d.metrics[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
  }

  fs::path out = fresh_directory(::testing::UnitTest::GetInstance()->current_test_info()->name());
  scenario::Scenario s;
  sumo::SumoSettings plant_settings;
  loop::SignalLayout layout;
  random::Rng rng = random::make_rng(3, 0);
  sumo::SumoPlant plant;
};

TEST_F(SmallPlant, EverySpawnedCommuterGetsAParkingDestination) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {4.5, 5.5});
  double chosen = 0.0;
  for (double c : day.choices) chosen += c;
  EXPECT_EQ(chosen, static_cast<double>(s.num_drivers()));
  // The day's demand, as written for plain SUMO: every commuter once, each with a parking stop at an
  // area of the network's layout.
  std::ifstream in(out / "run0" / "day1" / "demand.rou.xml");
  ASSERT_TRUE(in) << "demand.rou.xml missing";
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::set<std::string> areas;
  for (const auto& [location, ids] : s.sumo->network.parking_areas) areas.insert(ids.begin(), ids.end());
  const std::regex vehicle(R"re(<vehicle id="(commuter\d+)"[\s\S]*?<stop parkingArea="([^"]+)")re");
  std::set<std::string> vehicles;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), vehicle); it != std::sregex_iterator(); ++it) {
    EXPECT_TRUE(areas.count((*it)[2].str())) << (*it)[2].str();
    vehicles.insert((*it)[1].str());
  }
  EXPECT_EQ(vehicles.size(), s.num_drivers());
}

TEST_F(SmallPlant, OccupancyFedBackIsWhatSumoReportsParked) {
  plant.start_run(0, rng);
  for (std::size_t k = 0; k < 2; ++k) {
    const Day day = run_day(k, {0.0, 0.0});
    const std::vector<std::string> locations = layout.locations();
    for (std::size_t l = 0; l < locations.size(); ++l)
      EXPECT_EQ(day.occupancy[l], sumo_occupancy(s.sumo->network.parking_areas.at(locations[l]))) << locations[l];
    EXPECT_EQ(metric(day, "cbd_parked"), day.occupancy.back());
  }
}

TEST_F(SmallPlant, FullCbdMakesDriversSearchAndRealisedDiffersFromIntended) {
  plant.start_run(0, rng);
  // No incentives: (almost) everyone chooses the City, which has 150 spaces for 300 commuters.
  const Day day = run_day(1, {0.0, 0.0});
  const double intended_city = day.choices[layout.num_locations() - 1] + day.choices[2 * layout.num_locations() - 1];
  EXPECT_GT(intended_city, 250.0);
  EXPECT_LE(day.occupancy.back(), 150.0);
  EXPECT_LT(day.occupancy.back(), intended_city);
  EXPECT_GT(metric(day, "failed_parkings") + metric(day, "overflows"), 50.0);
  EXPECT_GT(metric(day, "search_time_h"), 1.0);
}

class SmallPlantWithSearchLimit : public SmallPlant {
 protected:
  static constexpr double kLimitS = 300.0;
  SmallPlantWithSearchLimit() : SmallPlant([](sumo::SumoSettings& settings) { settings.search_limit_s = kLimitS; }) {}
};

TEST_F(SmallPlantWithSearchLimit, DriversWhoSearchTooLongLeaveAndCountAsFailed) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {0.0, 0.0});  // ~290 commuters for the CBD's 150 spaces
  // Those who gave up are marked in the day's demand and are gone from SUMO.
  std::ifstream in(out / "run0" / "day1" / "demand.rou.xml");
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex gave_up(R"re(<vehicle id="(commuter\d+)"[^>]*>(?:(?!</vehicle>)[\s\S])*ergopark\.gave_up_s)re");
  std::set<std::string> left;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), gave_up); it != std::sregex_iterator(); ++it)
    left.insert((*it)[1].str());
  EXPECT_GT(left.size(), 50U);
  for (const std::string& v : libsumo::Vehicle::getIDList()) EXPECT_FALSE(left.count(v)) << v << " is still driving";
  EXPECT_GE(metric(day, "failed_parkings"), static_cast<double>(left.size()));
  // Each commuter once: parked somewhere or failed (a give-up counted again on arrival would break it).
  double parked = 0.0;
  for (double y : day.occupancy) parked += y;
  EXPECT_EQ(parked + metric(day, "failed_parkings"), static_cast<double>(s.num_drivers()));
  // Nobody searched longer than the limit: without it, cars cruise until the day ends (~1 h each).
  EXPECT_LE(metric(day, "search_time_h"), (metric(day, "failed_parkings") + metric(day, "overflows")) * kLimitS / 3600.0);
  EXPECT_GT(metric(day, "search_time_h"), 0.0);
}

// mean_trip_min averages every commuter who set off, those who gave up too (until they gave up): its
// total is then the commuters' time on the road (vehicle_hours) plus their waits to be inserted, to within
// a SUMO step per commuter. Averaged over the parked alone it would miss the ~100 who searched in vain.
TEST_F(SmallPlantWithSearchLimit, MeanTripCountsTheCommutersWhoFailedToPark) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {0.0, 0.0});
  ASSERT_GT(metric(day, "failed_parkings"), 50.0);
  const double n = static_cast<double>(s.num_drivers());
  const double trip_h = metric(day, "mean_trip_min") * n / 60.0;
  const double on_road_h = metric(day, "vehicle_hours"), waited_h = metric(day, "depart_delay_min") * n / 60.0;
  EXPECT_GE(trip_h, on_road_h - n * 1.0 / 3600.0);
  EXPECT_LE(trip_h, on_road_h + waited_h + n * 1.0 / 3600.0);
}

// One park-and-ride trip through the door to SUMO, against a hand computation from networks/small's
// lane lengths and buses.rou.xml's timetable. Walkers without interaction and at exactly SUMO's default
// 1.39 m/s (no speed deviation), so that a walk takes its length over that speed.
TEST(PersonTrip, ParkAndRideFollowsWalkingDistancesAndTheTimetable) {
  const fs::path net = test_support::source_path("networks/small");
  auto traffic = sumo::make_libsumo_traffic();
  traffic->begin({"-n", (net / "small.net.xml").string(), "-a",
                  (net / "../vtypes.add.xml").string() + "," + (net / "parking.add.xml").string(), "-r",
                  (net / "buses.rou.xml").string(), "--pedestrian.model", "nonInteracting", "--default.speeddev", "0",
                  "--no-step-log", "true", "--no-warnings", "true"},
                 {});
  traffic->add_route("home_to_s1", traffic->route("hwb_hwa", "s1ol0a_s1ol0b"));
  traffic->add_parking_vehicle("car", "home_to_s1", "commuter_electric", "pa_s1", 36000.0);
  constexpr double kWalk = 1.39;
  double parked_s = -1.0, at_stop_s = -1.0, bus_in_city_s = -1.0, arrived_s = -1.0;
  sumo::Place place;
  std::string bus;
  int aboard = 0;  // the most persons on that bus on its way
  for (int step = 0; step < 3600 && arrived_s < 0.0; ++step) {
    traffic->step();
    const double now = traffic->time_s();
    for (const std::string& v : traffic->departed())
      if (traffic->line(v) == "L12") bus = v;  // the line's latest bus
    if (parked_s < 0.0 && !traffic->parking_started().empty()) {
      parked_s = now;
      place = traffic->parked_place("car");
      EXPECT_EQ(place.edge, "s1ol0a_s1ol0b");
      EXPECT_EQ(traffic->parked("pa_s1"), 1);  // the car holds its space while its driver rides on
      EXPECT_TRUE(traffic->add_person_trip("commuter", place, "cC2_cC3"));
    }
    if (at_stop_s < 0.0 && parked_s >= 0.0 && traffic->waiting_at("bs_s1_in") == 1) at_stop_s = now;
    if (bus_in_city_s < 0.0 && at_stop_s >= 0.0) {
      const sumo::BusState state = traffic->bus_state(bus);
      if (state.at_stop == "bs_cbd_eb") bus_in_city_s = now;  // and the commuter got off
      else aboard = std::max(aboard, state.persons);
    }
    for (const std::string& p : traffic->persons_arrived())
      if (p == "commuter") arrived_s = now;
  }
  ASSERT_GE(arrived_s, 0.0);
  EXPECT_EQ(aboard, 1);
  EXPECT_EQ(traffic->parked("pa_s1"), 1);
  // To the bus stop: the rest of the car park's lane (500 m), s1ol0b_s1i (148.48 m), to the middle of
  // bs_s1_in on s1i_hwm (22.5 m). Tolerance 5 s: SUMO's walk counts whole steps and the junctions.
  EXPECT_NEAR(at_stop_s - parked_s, (500.0 - place.pos_m + 148.48 + 22.5) / kWalk, 5.0);
  // The bus: flow bus_L12 departs every 600 s from 0 and leaves bs_s1_in at 149 s into its run at the
  // earliest, reaching bs_cbd_eb (until 358 s, a dwell of 20 s) at 338 s; the commuter takes the first
  // that leaves after it arrived. In traffic a bus runs up to 90 s behind its timetable (at most that late).
  const double run_start_s = std::ceil((at_stop_s - 149.0) / 600.0) * 600.0;
  EXPECT_EQ(bus, fmt::format("bus_L12.{}", static_cast<int>(run_start_s / 600.0)));
  EXPECT_GE(bus_in_city_s, run_start_s + 338.0);
  EXPECT_LE(bus_in_city_s, run_start_s + 338.0 + 90.0);
  // From bs_cbd_eb (ends 164.2 m along cB1_cC1, 179.2 m long) over cC1_cC2 (179.2 m) to the middle of
  // cC2_cC3 (89.6 m); the person gets off when the bus has stopped. Tolerance 5 s, as above.
  EXPECT_NEAR(arrived_s - bus_in_city_s, (179.2 - 164.2 + 179.2 + 89.6) / kWalk, 5.0);
  traffic->end();
}

// Park-and-ride: commuters go on from their car park on foot and by bus (the day long enough for the
// last of them, who park about an hour into it, to ride in).
void with_persons(sumo::SumoSettings& settings) {
  settings.persons = true;
  settings.day_end_s = 7200.0;
}

class SmallPlantWithPersons : public SmallPlant {
 protected:
  SmallPlantWithPersons() : SmallPlant(with_persons) {}
};

// With the CBD over full and a search limit, ~100 commuters never park: their trips count door to door
// until they gave up, so the door-to-door totals still add up to person_hours (the identity above), which
// they would miss by those commuters' hours if the means left them out.
class SmallPlantWithPersonsAndSearchLimit : public SmallPlant {
 protected:
  SmallPlantWithPersonsAndSearchLimit()
      : SmallPlant([](sumo::SumoSettings& settings) {
          with_persons(settings);
          settings.search_limit_s = 300.0;
        }) {}
};

TEST_F(SmallPlantWithPersonsAndSearchLimit, DoorToDoorCountsTheCommutersWhoFailedToPark) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {0.0, 0.0});
  ASSERT_GT(metric(day, "failed_parkings"), 50.0);
  const double city = day.choices[layout.num_locations() - 1] + day.choices[2 * layout.num_locations() - 1];
  const double drivers = static_cast<double>(s.num_drivers());
  const double door_to_door_s =
      60.0 * (metric(day, "door_to_door_city_min") * city + metric(day, "door_to_door_suburbs_min") * (drivers - city));
  // Tolerance: 2 s per commuter (whole steps), plus the waits to be inserted, which door to door counts
  // and person_hours (time on the road and on foot) does not.
  const double waited_s = metric(day, "depart_delay_min") * 60.0 * drivers;
  EXPECT_GE(door_to_door_s, metric(day, "person_hours") * 3600.0 - 2.0 * drivers);
  EXPECT_LE(door_to_door_s, metric(day, "person_hours") * 3600.0 + waited_s + 2.0 * drivers);
}

TEST_F(SmallPlantWithPersons, EveryCommuterWhoParkedArrivesAndTheTimesAddUp) {
  plant.start_run(0, rng);
  // Uncongested: small.yaml's feedforward incentives, at which every location has room (111 to the City
  // for its 150 spaces in this run; 4.5 and 5.5 send ~200 there, 5.5 and 6.5 nobody).
  const Day day = run_day(1, {5.1, 6.0});
  ASSERT_GT(day.occupancy.back(), 50.0);
  const double city = day.choices[layout.num_locations() - 1] + day.choices[2 * layout.num_locations() - 1];
  const double drivers = static_cast<double>(s.num_drivers());
  ASSERT_EQ(metric(day, "failed_parkings"), 0.0);
  EXPECT_EQ(metric(day, "persons_not_arrived"), 0.0);
  // Door to door is the car's part (vehicle_hours) plus walking, waiting and riding; summed per person
  // it is person_hours. Tolerance 2 s per commuter: each is counted in whole steps from the step of its
  // departure to that of its arrival.
  const double door_to_door_s =
      60.0 * (metric(day, "door_to_door_city_min") * city + metric(day, "door_to_door_suburbs_min") * (drivers - city));
  EXPECT_NEAR(metric(day, "person_hours") * 3600.0, door_to_door_s, 2.0 * drivers);
  const double on_foot_h = (metric(day, "walk_min") + metric(day, "wait_min") + metric(day, "bus_ride_min")) * drivers / 60.0;
  EXPECT_NEAR(metric(day, "person_hours"), metric(day, "vehicle_hours") + on_foot_h, 1e-6 * metric(day, "person_hours"));
  // Plausible: walking at 1.39 m/s, buses every 600 s. A suburb's car park is 490 m long and its bus
  // stop 150-700 m on, the CBD stop to a CBD edge's middle 0.1-1 km on foot: a park-and-ride commuter
  // walks at least 4 min; waits at most a headway, 5 min on average, when nobody is left behind; rides
  // 3-5 min (the timetable's 189 s plus traffic). Driving to the City and walking from a City car park
  // is quicker than all that.
  EXPECT_EQ(metric(day, "denied_boardings"), 0.0);
  EXPECT_LE(metric(day, "bus_load_max"), 70.0);
  EXPECT_GT(metric(day, "bus_load_max"), 0.0);
  EXPECT_GT(metric(day, "walk_min") * drivers, 4.0 * (drivers - city));
  EXPECT_LT(metric(day, "wait_min") * drivers, 10.0 * (drivers - city));
  EXPECT_GT(metric(day, "bus_ride_min") * drivers, 3.0 * (drivers - city));
  EXPECT_LT(metric(day, "bus_ride_min") * drivers, 6.0 * (drivers - city));
  EXPECT_GT(metric(day, "door_to_door_suburbs_min"), metric(day, "door_to_door_city_min"));
  // Per location chosen: the City's is door_to_door_city_min; the suburbs', weighted by the commuters
  // who chose each, make door_to_door_suburbs_min (every commuter arrived). Tolerance: rounding only.
  EXPECT_NEAR(metric(day, "mean_door_to_door_min.city"), metric(day, "door_to_door_city_min"), 1e-9);
  double suburbs_min = 0.0;
  for (std::size_t l = 0; l + 1 < layout.num_locations(); ++l)
    suburbs_min += metric(day, "mean_door_to_door_min." + layout.locations()[l]) *
                   (day.choices[l] + day.choices[layout.num_locations() + l]);
  EXPECT_NEAR(suburbs_min / (drivers - city), metric(day, "door_to_door_suburbs_min"), 1e-9);
  // Per line: the fullest bus of all is the fullest of some line, and the mean over all lies between
  // the lines' means (a mean of them weighted by bus-seconds).
  const double max_l12 = metric(day, "bus_load_max.L12"), max_l21 = metric(day, "bus_load_max.L21");
  EXPECT_EQ(std::max(max_l12, max_l21), metric(day, "bus_load_max"));
  const double mean_l12 = metric(day, "bus_load_mean.L12"), mean_l21 = metric(day, "bus_load_mean.L21");
  EXPECT_GT(std::min(mean_l12, mean_l21), 0.0);  // both lines carry park-and-ride commuters into the City
  EXPECT_GE(metric(day, "bus_load_mean"), std::min(mean_l12, mean_l21) - 1e-9);
  EXPECT_LE(metric(day, "bus_load_mean"), std::max(mean_l12, mean_l21) + 1e-9);
  // Electric cars charge at the suburbs' 22 kW stations for the rest of the day.
  EXPECT_GT(metric(day, "energy_charged_kwh"), 0.0);
}

TEST_F(SmallPlant, WithoutPersonsATripEndsAtTheCarPark) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {4.5, 5.5});
  EXPECT_EQ(metric(day, "person_hours"), metric(day, "vehicle_hours"));
  for (const char* name : {"walk_min", "wait_min", "bus_ride_min", "bus_load_max", "denied_boardings", "door_to_door_city_min"})
    EXPECT_EQ(metric(day, name), 0.0) << name;
  // What the plant does not measure is left out: door to door per location and bus loads per line
  // (persons), the chargers' occupancy and queue (finite chargers).
  for (const char* name : {"mean_door_to_door_min.suburb1", "bus_load_max.L12", "charger_occupancy", "ev_queue"})
    EXPECT_EQ(std::count(layout.metrics().begin(), layout.metrics().end(), name), 0) << name;
}

// How finite chargers keep a waiting car from charging (charging.hpp), through the door to SUMO: an
// electric car parked at pa_s1, over cs_s1 (22 kW, efficiency 0.95), with its battery's capacity set to
// its charge takes nothing for half an hour; given its capacity back it charges at 22 kW x 0.95. One
// parked in the City, where there is no charger, draws nothing meanwhile (so a waiting car's charge
// stays where it parked, rather than being drained and topped up to the capacity).
TEST(ParkedBattery, ACapacityAtTheChargeStopsChargingAndGivingItBackResumesIt) {
  const fs::path net = test_support::source_path("networks/small");
  auto traffic = sumo::make_libsumo_traffic();
  traffic->begin({"-n", (net / "small.net.xml").string(), "-a",
                  (net / "../vtypes.add.xml").string() + "," + (net / "parking.add.xml").string(), "--no-step-log",
                  "true", "--no-warnings", "true"},
                 {});
  traffic->add_route("home_to_s1", traffic->route("hwb_hwa", "s1ol0a_s1ol0b"));
  traffic->add_parking_vehicle("car", "home_to_s1", "commuter_electric", "pa_s1", 36000.0);
  traffic->add_route("home_to_city", traffic->route("hwb_hwa", traffic->parking_area_edge("pa_cbd_0")));
  traffic->add_parking_vehicle("city_car", "home_to_city", "commuter_electric", "pa_cbd_0", 36000.0);
  int parked = 0;
  for (int step = 0; step < 1800 && parked < 2; ++step) {
    traffic->step();
    parked += static_cast<int>(traffic->parking_started().size());
  }
  ASSERT_EQ(parked, 2);
  ASSERT_EQ(traffic->parked("pa_s1"), 1);
  const double city_wh = traffic->battery_wh("city_car");
  EXPECT_EQ(traffic->battery_capacity_wh("car"), 60000.0);  // networks/vtypes.add.xml
  const double parked_wh = traffic->battery_wh("car");
  traffic->set_battery_capacity_wh("car", parked_wh);
  for (int step = 0; step < 1800; ++step) traffic->step();
  // Tolerance: SUMO reports the charge to 0.01 Wh.
  EXPECT_NEAR(traffic->battery_wh("car"), parked_wh, 0.01);
  EXPECT_NEAR(traffic->battery_wh("city_car"), city_wh, 0.01);
  traffic->set_battery_capacity_wh("car", 60000.0);
  const double waited_wh = traffic->battery_wh("car");
  for (int step = 0; step < 500; ++step) traffic->step();
  // 500 s at 22 kW x 0.95 = 2902.78 Wh. Tolerance 0.01 Wh, the charge's precision: the capacity given
  // back counts from the next step, which charges at once.
  EXPECT_NEAR(traffic->battery_wh("car") - waited_wh, 22000.0 * 0.95 * 500.0 / 3600.0, 0.01);
  traffic->end();
}

// Finite chargers: 2 charge points per suburb (plant.chargers) against SUMO's charging of every parked
// electric car, the same commuters, departures and choices (seed 3; one within-day period, so step 0's
// random initial choices send electric cars to both suburbs). The period runs to 3 h: the first cars on
// a charger (parked at 30 of their 60 kWh, 86 min from full at 22 kW x 0.95) fill and hand it on.
struct ChargingDay {
  double energy_kwh = 0.0, occupancy = 0.0, queue = 0.0, duration_s = 0.0;
};
ChargingDay charging_day(const std::map<std::string, int>& chargers) {
  const scenario::Scenario s = small();
  sumo::SumoSettings settings = *s.sumo;
  settings.chargers = chargers;
  settings.time_scale = sumo::TimeScale::within_day;
  settings.day_end_s = settings.control_period_s = 3.0 * 3600.0;
  const loop::SignalLayout layout = layout_for(s, settings);
  sumo::SumoPlant plant(settings, s.suburb_names(), s.city, s.classes, std::nullopt);
  random::Rng rng = random::make_rng(3, 0);
  plant.start_run(0, rng);
  std::vector<double> row(layout.size(), 0.0);
  const loop::PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
  plant.step(0, std::vector<double>{5.1, 6.0}, rng, out);
  const auto& names = layout.metrics();
  const auto metric = [&](const char* name) {
    const auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1.0 : out.metrics[static_cast<std::size_t>(it - names.begin())];
  };
  return ChargingDay{metric("energy_charged_kwh"), metric("charger_occupancy"), metric("ev_queue"),
                     libsumo::Simulation::getTime()};  // the day began at 0
}

TEST(SumoChargers, FewChargersMakeAQueueAndChargeOnlyWhatTheyCan) {
  const ChargingDay unlimited = charging_day({});
  EXPECT_EQ(unlimited.queue, -1.0);  // left out without finite chargers
  EXPECT_EQ(unlimited.occupancy, -1.0);
  const ChargingDay few = charging_day({{"suburb1", 2}, {"suburb2", 2}});
  EXPECT_GT(few.queue, 0.0);
  EXPECT_GT(few.occupancy, 0.0);
  EXPECT_LE(few.occupancy, 1.0);
  EXPECT_LT(few.energy_kwh, unlimited.energy_kwh);
  // Only cars on a charger charge: the energy is the chargers' time in use at 22 kW x 0.95. Tolerance
  // two SUMO steps' charge (5.8 Wh each) per electric car: a car's charger time counts from the step in
  // which it parked or took the charger, its charge from the next, and the step it fills charges less.
  constexpr double kKw = 22.0 * 0.95;
  const double charger_h = few.occupancy * 4.0 * few.duration_s / 3600.0;
  EXPECT_NEAR(few.energy_kwh, charger_h * kKw, 60.0 * 2.0 * kKw / 3600.0);
  // More cars charged than there are chargers (each takes at most its 30 missing kWh): full cars
  // handed their chargers on.
  EXPECT_GT(few.energy_kwh, 4.0 * 30.0);
}

class SmallPlantWithShortBuses : public SmallPlant {
 protected:
  SmallPlantWithShortBuses()
      : SmallPlant([](sumo::SumoSettings& settings) {
          with_persons(settings);
          for (const char* line : {"L12", "L21"}) settings.bus_lines[line].capacity_persons = 10;
        }) {}
};

TEST_F(SmallPlantWithShortBuses, FullBusesLeavePeopleAtTheStop) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {5.1, 6.0});  // as above, where 70-person buses left nobody behind
  EXPECT_EQ(metric(day, "bus_load_max"), 10.0);
  EXPECT_GT(metric(day, "denied_boardings"), 50.0);
  // Left behind, they wait for later buses: longer than with 70 persons a bus (3.2 min a person there).
  EXPECT_GT(metric(day, "wait_min"), 6.0);
}

// Day-to-day learning (choice/learning.hpp): small.yaml's utilities written as attributes, with an
// attribute of value initial[l] at location l weighing `weight` and a base that makes up for it (so the
// fixed scenario chooses exactly as small.yaml does), for both classes or the electric one only;
// `measured` learns it from the plant with smoothing 1.
std::string small_with_attribute(const std::string& attribute, double weight, std::array<double, 3> initial,
                                 bool measured, bool combustion_too) {
  std::ifstream in(test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = std::regex_replace(text.str(), std::regex("network: \\.\\./networks/small"),
                                        "network: " + test_support::source_path("networks/small").string());
  const std::string learn = measured ? fmt::format("    measured: {{{}: 1}}\n", attribute) : "";
  const auto attributes = [&](std::array<double, 3> utility) {
    std::string block = "    attributes:\n";
    const char* locations[] = {"suburb1", "suburb2", "city"};
    for (std::size_t l = 0; l < 3; ++l)
      block += fmt::format("      {}: {{base: {}, {}: {}}}\n", locations[l], utility[l] - weight * initial[l], attribute, initial[l]);
    return block + fmt::format("    weights: {{base: 1, {}: {}}}\n", attribute, weight) + learn;
  };
  yaml = std::regex_replace(yaml, std::regex("    utility: \\{suburb1: -62.28, suburb2: -66, city: -53.12\\}\n"),
                            attributes({-62.28, -66, -53.12}));
  if (combustion_too)
    yaml = std::regex_replace(yaml, std::regex("    utility: \\{suburb1: -51.5, suburb2: -61, city: -35\\}\n"),
                              attributes({-51.5, -61, -35}));
  return yaml;
}

// Two days of a scenario's plant, its settings edited, at the offer (5.1, 6.0) with seed 3: each day's
// metric by name, and its choices (classes x locations).
struct TwoDays {
  std::vector<std::function<double(const std::string&)>> metric;
  std::vector<std::vector<double>> choices;
};
TwoDays two_days(const std::string& yaml, const SettingsEdit& edit) {
  const scenario::Scenario s = scenario::parse_scenario(yaml, "learning.yaml");
  const sumo::SumoSettings settings = edited(*s.sumo, edit);
  const loop::SignalLayout layout = layout_for(s, settings);
  sumo::SumoPlant plant(settings, s.suburb_names(), s.city, s.classes, std::nullopt);
  random::Rng rng = random::make_rng(3, 0);
  plant.start_run(0, rng);
  TwoDays days;
  for (std::size_t k = 0; k < 2; ++k) {
    std::vector<double> row(layout.size(), 0.0);
    const loop::PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
    plant.step(k, std::vector<double>{5.1, 6.0}, rng, out);
    const std::vector<double> metrics(out.metrics.begin(), out.metrics.end());
    days.metric.push_back([metrics, names = layout.metrics()](const std::string& name) {
      return metrics[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
    });
    days.choices.emplace_back(out.choices.begin(), out.choices.end());
  }
  return days;
}

// Commuters of the classes given choosing a suburb on day 1 (small: 2 suburbs, then the City).
double to_suburbs(const std::vector<double>& choices, std::initializer_list<std::size_t> classes) {
  double total = 0.0;
  for (std::size_t c : classes) total += choices[c * 3] + choices[c * 3 + 1];
  return total;
}

// Crowded buses make park-and-ride slow; commuters who learn that choose the suburbs less the next day
// than those who keep the fixed times. Day 0 is the same in both (random initial choices); with the
// measured times (travel_time_min, 20 at first, -0.5 a minute) the suburbs' utility falls by 0.5 (suburb
// minutes - 20) and the City's by 0.5 (City minutes - 20), so the suburbs lose whenever park-and-ride
// took longer than driving to the City. Tolerance: 30 of ~190 suburban choices, several binomial
// standard deviations (~8).
TEST(SumoLearning, SlowParkAndRideTodayMeansFewerInTheSuburbsTomorrow) {
  const auto short_buses = [](sumo::SumoSettings& settings) {
    with_persons(settings);
    for (const char* line : {"L12", "L21"}) settings.bus_lines[line].capacity_persons = 10;
  };
  const auto learning = [&](bool measured) {
    return two_days(small_with_attribute("travel_time_min", -0.5, {20, 20, 20}, measured, true), short_buses);
  };
  const TwoDays fixed = learning(false), learned = learning(true);
  const double suburb_min = learned.metric[0]("door_to_door_suburbs_min");
  EXPECT_EQ(fixed.metric[0]("door_to_door_suburbs_min"), suburb_min);  // day 0 is the same draw
  ASSERT_GT(suburb_min, learned.metric[0]("door_to_door_city_min"));
  EXPECT_LT(to_suburbs(learned.choices[1], {0, 1}), to_suburbs(fixed.choices[1], {0, 1}) - 30.0);
}

// Electric cars that learn charge_kwh (20 kWh expected in the suburbs, 0 in the City, +1 utility a kWh)
// shun the suburbs after a day with 2 chargers per suburb, where most of them charged nothing (every
// one is counted, waiting or not). Day 0 is the same draw for both; the combustion class keeps
// small.yaml's utilities, and with common random numbers (every decision consumes the same draws) the
// same choices. Tolerance 15 cars, a quarter of the class: learning moves far more (measured, seed 3:
// day 0's 50 electric cars in the suburbs took 1.6 kWh each, a shift of about -18; the next day 60
// chose a suburb with fixed attributes, 0 with learned ones).
TEST(SumoLearning, FewChargersTodayMeanFewerElectricCarsInTheSuburbsTomorrow) {
  const auto few_chargers = [](sumo::SumoSettings& settings) { settings.chargers = {{"suburb1", 2}, {"suburb2", 2}}; };
  const auto learning = [&](bool measured) {
    return two_days(small_with_attribute("charge_kwh", 1.0, {20, 20, 0}, measured, false), few_chargers);
  };
  const TwoDays fixed = learning(false), learned = learning(true);
  EXPECT_EQ(fixed.metric[0]("energy_charged_kwh"), learned.metric[0]("energy_charged_kwh"));  // the same day 0
  EXPECT_GT(learned.metric[0]("ev_queue"), 5.0);
  EXPECT_LT(to_suburbs(learned.choices[1], {0}), to_suburbs(fixed.choices[1], {0}) - 15.0);
  EXPECT_EQ(to_suburbs(learned.choices[1], {1}), to_suburbs(fixed.choices[1], {1}));  // it does not learn
}

// The closed loop over days: suburban occupancy near the references on average (days 7-13 of one run).
// Measured (ergopark ensemble scenarios/small.yaml --runs 1 --days 14 --seed S --policy P, the same
// run): the tuned feedback within 3 % of both references for seeds 1-5 and 11 (suburb1 73.3-77.3 of 75,
// suburb2 103.7-106.3 of 105; seed 11: 76.1 and 104.0), the 7-day mean varying by about 2 % across
// seeds; small.yaml's fixed incentive {5, 6} 31-35 (-53 to -58 %) and 116-118 (+11 to +13 %) for seeds
// 1-3 and 11; none 0 and 0. Tolerance 8 %, four times that spread and below the fixed incentive's miss
// on either suburb. (A constant at the model's pi*, which is the controllers' feedforward, passes too:
// 78.4 and 103.1 for seed 11; the feedback only corrects what the model gets wrong, little here.)
TEST(SumoClosedLoop, MeanSuburbanOccupancyNearReferences) {
  const scenario::Scenario s = small();
  const loop::SignalLayout layout = s.signal_layout(s.plant_metrics());
  loop::EnsembleOptions options;
  options.runs = 1;
  options.steps = 14;
  options.seed = 11;
  const auto stats = loop::run_ensemble(
      s.feedback_loop(), [&] { return std::make_unique<sumo::SumoPlant>(*s.sumo, s.suburb_names(), s.city, s.classes, std::nullopt); },
      layout, options);
  for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
    double mean = 0.0;
    for (std::size_t k = 7; k < options.steps; ++k) mean += stats.mean(k, 2 * s.suburbs.size() + j);
    mean /= static_cast<double>(options.steps - 7);
    EXPECT_NEAR(mean, s.suburbs[j].control.reference, 0.08 * s.suburbs[j].control.reference) << s.suburbs[j].name;
  }
}

}  // namespace
}  // namespace ergopark
