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

#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <cmath>
#include <set>
#include <sstream>

namespace ergopark {
namespace {

namespace fs = std::filesystem;

scenario::Scenario small() { return scenario::load_scenario(test_support::source_path("scenarios/small.yaml")); }

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ergopark_sumo_test_" + name);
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

class SmallPlant : public ::testing::Test {
 protected:
  explicit SmallPlant(const SettingsEdit& edit = {})
      : s(small()), layout(s.signal_layout(sumo::metric_names())),
        plant(edited(*s.sumo, edit), s.suburb_names(), s.city, s.classes, out) {}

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

// One park-and-ride trip through the door to SUMO, against a hand computation from networks/small's
// lane lengths and buses.rou.xml's timetable. Walkers without interaction and at exactly SUMO's default
// 1.39 m/s (no speed deviation), so that a walk takes its length over that speed.
TEST(PersonTrip, ParkAndRideFollowsWalkingDistancesAndTheTimetable) {
  const fs::path net = test_support::source_path("networks/small");
  auto traffic = sumo::make_libsumo_traffic();
  traffic->begin({"-n", (net / "small.net.xml").string(), "-a",
                  (net / "../vtypes.add.xml").string() + "," + (net / "parking.add.xml").string(), "-r",
                  (net / "buses.rou.xml").string(), "--pedestrian.model", "nonInteracting", "--default.speeddev", "0",
                  "--no-step-log", "true", "--no-warnings", "true"});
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
      traffic->add_person_trip("commuter", place, "cC2_cC3");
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
  // Electric cars charge at the suburbs' 22 kW stations for the rest of the day.
  EXPECT_GT(metric(day, "energy_charged_kwh"), 0.0);
}

TEST_F(SmallPlant, WithoutPersonsATripEndsAtTheCarPark) {
  plant.start_run(0, rng);
  const Day day = run_day(1, {4.5, 5.5});
  EXPECT_EQ(metric(day, "person_hours"), metric(day, "vehicle_hours"));
  for (const char* name : {"walk_min", "wait_min", "bus_ride_min", "bus_load_max", "denied_boardings", "door_to_door_city_min"})
    EXPECT_EQ(metric(day, name), 0.0) << name;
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

// Day-to-day learning (choice/learning.hpp): small.yaml's utilities written as attributes, with a
// travel_time_min of 20 at every location (so the fixed scenario chooses exactly as small.yaml does)
// weighing -0.5 a minute; `measured` learns it from the plant with smoothing 1.
std::string small_with_travel_times(bool measured) {
  std::ifstream in(test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = std::regex_replace(text.str(), std::regex("network: \\.\\./networks/small"),
                                        "network: " + test_support::source_path("networks/small").string());
  const std::string learn = measured ? "    measured: {travel_time_min: 1}\n" : "";
  const auto attributes = [&](double s1, double s2, double city) {
    return fmt::format("    attributes:\n      suburb1: {{base: {}, travel_time_min: 20}}\n"
                       "      suburb2: {{base: {}, travel_time_min: 20}}\n      city: {{base: {}, travel_time_min: 20}}\n"
                       "    weights: {{base: 1, travel_time_min: -0.5}}\n{}",
                       s1 + 10.0, s2 + 10.0, city + 10.0, learn);
  };
  yaml = std::regex_replace(yaml, std::regex("    utility: \\{suburb1: -62.28, suburb2: -66, city: -53.12\\}\n"),
                            attributes(-62.28, -66, -53.12));
  yaml = std::regex_replace(yaml, std::regex("    utility: \\{suburb1: -51.5, suburb2: -61, city: -35\\}\n"),
                            attributes(-51.5, -61, -35));
  return yaml;
}

// Commuters choosing a suburb on day 1 after day 0 with 10-person buses (same seed, same day 0), and
// day 0's mean door-to-door minutes of those who chose a suburb and the City.
struct LearnedDay {
  double suburbs = 0.0, suburb_min = 0.0, city_min = 0.0;
};
LearnedDay day_after_short_buses(bool measured) {
  const scenario::Scenario s = scenario::parse_scenario(small_with_travel_times(measured), "learning.yaml");
  EXPECT_EQ(s.classes[0].measured.size(), measured ? 1U : 0U);
  sumo::SumoSettings settings = *s.sumo;
  with_persons(settings);
  for (const char* line : {"L12", "L21"}) settings.bus_lines[line].capacity_persons = 10;
  const loop::SignalLayout layout = s.signal_layout(sumo::metric_names());
  sumo::SumoPlant plant(settings, s.suburb_names(), s.city, s.classes, std::nullopt);
  random::Rng rng = random::make_rng(3, 0);
  plant.start_run(0, rng);
  LearnedDay result;
  for (std::size_t k = 0; k < 2; ++k) {
    std::vector<double> row(layout.size(), 0.0);
    const loop::PlantOutput out{layout.occupancy(row), layout.choices(row), layout.metrics(row)};
    const std::vector<double> offer{5.1, 6.0};
    plant.step(k, offer, rng, out);
    const auto& names = layout.metrics();
    const auto metric = [&](const char* name) {
      return out.metrics[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin())];
    };
    if (k == 0) {
      result.suburb_min = metric("door_to_door_suburbs_min");
      result.city_min = metric("door_to_door_city_min");
    }
    const std::size_t locations = layout.num_locations();
    if (k == 1)
      for (std::size_t c = 0; c < s.classes.size(); ++c)
        for (std::size_t l = 0; l + 1 < locations; ++l) result.suburbs += out.choices[c * locations + l];
  }
  return result;
}

// Crowded buses make park-and-ride slow; commuters who learn that choose the suburbs less the next day
// than those who keep the fixed times. Day 0 is the same in both (random initial choices); with the
// measured times the suburbs' utility falls by 0.5 (suburb minutes - 20) and the City's by 0.5 (City
// minutes - 20), so the suburbs lose whenever park-and-ride took longer than driving to the City.
// Tolerance: 30 of ~190 suburban choices, several binomial standard deviations (~8).
TEST(SumoLearning, SlowParkAndRideTodayMeansFewerInTheSuburbsTomorrow) {
  const LearnedDay fixed = day_after_short_buses(false);
  const LearnedDay learned = day_after_short_buses(true);
  EXPECT_EQ(fixed.suburb_min, learned.suburb_min);  // day 0 is the same draw
  ASSERT_GT(learned.suburb_min, learned.city_min);
  EXPECT_LT(learned.suburbs, fixed.suburbs - 30.0);
}

// The closed loop over days: suburban occupancy near the references on average. Tolerance: 25 % of
// the reference, since a single run of 14 days has few days past the transient and the per-day spread
// of the lag loop is of that order.
TEST(SumoClosedLoop, MeanSuburbanOccupancyNearReferences) {
  const scenario::Scenario s = small();
  const loop::SignalLayout layout = s.signal_layout(sumo::metric_names());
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
    EXPECT_NEAR(mean, s.suburbs[j].control.reference, 0.25 * s.suburbs[j].control.reference) << s.suburbs[j].name;
  }
}

}  // namespace
}  // namespace ergopark
