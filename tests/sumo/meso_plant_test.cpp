// The mesoscopic SUMO plant (model: meso) against the microscopic one on the same days of networks/small
// (label "sumo"): the same seed and incentives give the same commuters, departures and choices, so where
// a capacity binds both models must park exactly the same numbers in each location; congestion metrics
// agree within the tolerances below (README.md, "Mesoscopic SUMO").
#include "app/commands.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"
#include "sumo/sumo_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace ergopark {
namespace {

struct DayResult {
  std::vector<double> occupancy, choices;
  std::map<std::string, double> metrics;
};

// Suburb incentives of the days compared: none (the CBD's 150 spaces bind for ~290 commuters; searchers
// overflow between CBD areas by the rerouters' rule), and a large one for suburb1 (its 250 spaces bind;
// in both models the 50 who find it full give up within the search limit before reaching suburb2).
const std::vector<std::vector<double>> kIncentives{{0.0, 0.0}, {14.0, 0.0}};
constexpr double kSearchLimitS = 300.0;  // searchers leave after 5 min in both models

std::vector<DayResult> run_days(sumo::TrafficModel model) {
  const scenario::Scenario s = scenario::load_scenario(test_support::source_path("scenarios/small.yaml"));
  sumo::SumoSettings settings = *s.sumo;
  settings.model = model;
  settings.search_limit_s = kSearchLimitS;
  const loop::SignalLayout layout = s.signal_layout(sumo::metric_names());
  sumo::SumoPlant plant(settings, s.suburb_names(), s.city, s.classes, std::nullopt);
  random::Rng rng = random::make_rng(5, 0);
  plant.start_run(0, rng);
  std::vector<DayResult> days;
  for (std::size_t k = 0; k < kIncentives.size(); ++k) {
    std::vector<double> row(layout.size(), 0.0);
    const auto occupancy = layout.occupancy(row), choices = layout.choices(row), metrics = layout.metrics(row);
    plant.step(k + 1, kIncentives[k], rng, loop::PlantOutput{occupancy, choices, metrics});
    DayResult d{{occupancy.begin(), occupancy.end()}, {choices.begin(), choices.end()}, {}};
    for (std::size_t m = 0; m < metrics.size(); ++m) d.metrics[layout.metrics()[m]] = metrics[m];
    days.push_back(std::move(d));
  }
  return days;
}

TEST(MesoPlant, AgreesWithMicroOnTheSameDays) {
  const std::vector<DayResult> micro = run_days(sumo::TrafficModel::micro);
  const std::vector<DayResult> meso = run_days(sumo::TrafficModel::meso);
  for (std::size_t k = 0; k < micro.size(); ++k) {
    SCOPED_TRACE("day with incentives " + std::to_string(kIncentives[k][0]) + ", " + std::to_string(kIncentives[k][1]));
    for (const auto& [name, value] : micro[k].metrics)
      std::printf("day %zu %-20s micro %10.3f meso %10.3f\n", k + 1, name.c_str(), value, meso[k].metrics.at(name));
    EXPECT_EQ(meso[k].choices, micro[k].choices);  // the same commuters chose the same
    EXPECT_EQ(meso[k].occupancy, micro[k].occupancy);  // exact: every location binds or takes all who came
    EXPECT_EQ(meso[k].metrics.at("overflows") > 0, micro[k].metrics.at("overflows") > 0);
    // Commuter time on the road agrees within 35 % (measured: 31 % and 26 % low: meso has no queues at
    // the areas' entrances nor car following). CBD vehicle-km, speeds, halting, emissions and time loss are not compared: a micro
    // searcher with nowhere to go cruises the CBD, a meso one waits at its full area (README.md).
    EXPECT_NEAR(meso[k].metrics.at("vehicle_hours"), micro[k].metrics.at("vehicle_hours"),
                0.35 * micro[k].metrics.at("vehicle_hours"));
  }
  // Which capacities bound: the CBD's on the first day, suburb1's on the second.
  EXPECT_EQ(micro[0].occupancy.back(), 150.0);
  EXPECT_EQ(micro[1].occupancy.front(), 250.0);
}

namespace fs = std::filesystem;

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// scenarios/small.yaml with `model: meso`, in a fresh directory (its network by absolute path).
fs::path meso_small(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ergopark_meso_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string text = read_text(test_support::source_path("scenarios/small.yaml"));
  text = std::regex_replace(text, std::regex("  type: sumo\n  network: \\.\\./networks/small"),
                            "  type: sumo\n  model: meso\n  network: " + test_support::source_path("networks/small").string());
  EXPECT_NE(text.find("model: meso"), std::string::npos);
  std::ofstream(dir / "small-meso.yaml") << text;
  return dir / "small-meso.yaml";
}

int cli(std::vector<std::string> args) {
  args.insert(args.begin(), "ergopark");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return app::run_cli(static_cast<int>(argv.size()), argv.data());
}

// `tune --identify` probes the meso plant as it probes micro: the measured sensitivities J near the
// logit's (30 %, as the micro test allows: 8 probing days of 300 commuters).
TEST(MesoCli, TuneIdentifiesTheMesoPlant) {
  const fs::path scenario = meso_small("identify");
  const fs::path out = scenario.parent_path() / "tuned.yaml";
  ASSERT_EQ(cli({"tune", scenario.string(), "--out", out.string(), "--identify", "8"}), 0);
  const std::string tuned = read_text(out);
  EXPECT_NE(tuned.find("identified from 8 probing days in SUMO"), std::string::npos);
  EXPECT_NE(tuned.find("model: meso"), std::string::npos);
  const std::regex sensitivity(R"(J = ([0-9.]+) vehicles per unit \(logit: ([0-9.]+)\))");
  std::size_t found = 0;
  for (auto it = std::sregex_iterator(tuned.begin(), tuned.end(), sensitivity); it != std::sregex_iterator(); ++it) {
    ++found;
    EXPECT_NEAR(std::stod((*it)[1]), std::stod((*it)[2]), 0.3 * std::stod((*it)[2])) << it->str();
  }
  EXPECT_EQ(found, 2U);
}

// `compare` in meso: incentives move commuters out of the CBD and cut the search, as in micro.
TEST(MesoCli, CompareRanksThePoliciesInMeso) {
  const fs::path scenario = meso_small("compare");
  const fs::path out = scenario.parent_path() / "compare";
  ASSERT_EQ(cli({"compare", scenario.string(), "--out", out.string(), "--runs", "1", "--days", "6", "--seed", "2", "-q"}), 0);
  std::map<std::string, std::map<std::string, double>> table;  // policy -> signal -> mean
  std::istringstream csv(read_text(out / "comparison.csv"));
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::stringstream fields(line);
    std::string policy, signal, mean;
    std::getline(fields, policy, ',');
    std::getline(fields, signal, ',');
    std::getline(fields, mean, ',');
    table[policy][signal] = std::stod(mean);
  }
  ASSERT_TRUE(table.count("none") && table.count("controlled") && table.count("fixed"));
  EXPECT_LT(table.at("controlled").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("metric.search_time_h"), table.at("none").at("metric.search_time_h"));
}

}  // namespace
}  // namespace ergopark
