// The SUMO plant on networks/small (label "sumo"). libsumo holds one simulation per process, and
// ctest runs every test case below in a process of its own.
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"
#include "sumo/sumo_plant.hpp"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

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

sumo::SumoSettings with_search_limit(sumo::SumoSettings settings, std::optional<double> limit_s) {
  settings.search_limit_s = limit_s;
  return settings;
}

class SmallPlant : public ::testing::Test {
 protected:
  explicit SmallPlant(std::optional<double> search_limit_s = std::nullopt)
      : s(small()), layout(s.signal_layout(sumo::metric_names())),
        plant(with_search_limit(*s.sumo, search_limit_s), s.suburb_names(), s.city, s.classes, out) {}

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
  SmallPlantWithSearchLimit() : SmallPlant(kLimitS) {}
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
