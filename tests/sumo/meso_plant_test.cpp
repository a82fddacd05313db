// The mesoscopic SUMO plant (model: meso) against the microscopic one on the same days of networks/small
// (label "sumo"): the same seed and incentives give the same commuters, departures and choices, so where
// a capacity binds both models must park exactly the same numbers in each location; congestion metrics
// agree within the tolerances below (docs/sumo-plants.md, "Mesoscopic SUMO").
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"
#include "sumo/sumo_plant.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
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
  const loop::SignalLayout layout = s.signal_layout(s.plant_metrics());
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
  const scenario::Scenario small = scenario::load_scenario(test_support::source_path("scenarios/small.yaml"));
  double commuters = 0;
  for (const choice::DriverClass& c : small.classes) commuters += static_cast<double>(c.count);
  const std::vector<DayResult> micro = run_days(sumo::TrafficModel::micro);
  const std::vector<DayResult> meso = run_days(sumo::TrafficModel::meso);
  for (std::size_t k = 0; k < micro.size(); ++k) {
    SCOPED_TRACE("day with incentives " + std::to_string(kIncentives[k][0]) + ", " + std::to_string(kIncentives[k][1]));
    for (const auto& [name, value] : micro[k].metrics)
      std::printf("day %zu %-20s micro %10.3f meso %10.3f\n", k + 1, name.c_str(), value, meso[k].metrics.at(name));
    EXPECT_EQ(meso[k].choices, micro[k].choices);  // the same commuters chose the same
    EXPECT_EQ(meso[k].occupancy, micro[k].occupancy);  // exact: every location binds or takes all who came
    EXPECT_EQ(meso[k].metrics.at("overflows") > 0, micro[k].metrics.at("overflows") > 0);
    // Commuter time on the road agrees within 25 % (measured: 22 % low with the CBD full, 0.5 % with
    // suburb1 full: meso has no car following, and its entrance queues are kept in ergopark's books, not
    // on the road). CBD vehicle-km within 10 % (measured 0.8 % and 4 %): a meso searcher with nowhere to
    // park is counted as cruising the CBD as a micro one does (without that, meso's were 72 % low).
    // Speeds, halting, emissions and time loss are not compared (docs/sumo-plants.md).
    EXPECT_NEAR(meso[k].metrics.at("vehicle_hours"), micro[k].metrics.at("vehicle_hours"),
                0.25 * micro[k].metrics.at("vehicle_hours"));
    EXPECT_NEAR(meso[k].metrics.at("cbd_vehicle_km"), micro[k].metrics.at("cbd_vehicle_km"),
                0.10 * micro[k].metrics.at("cbd_vehicle_km"));
    // Insertion waits are whole SUMO steps, so the mean is 0 or at least one step over all commuters: the
    // rounding residue of step times once read as a delay of 1e-7 min where nobody waited.
    const double one_step_min = small.sumo->step_length_s / (60.0 * commuters);
    for (const DayResult* day : {&micro[k], &meso[k]}) {
      const double delay = day->metrics.at("depart_delay_min");
      EXPECT_TRUE(delay == 0.0 || delay >= one_step_min * (1 - 1e-9)) << "depart_delay_min " << delay;
    }
  }
  // Which capacities bound: the CBD's on the first day, suburb1's on the second.
  EXPECT_EQ(micro[0].occupancy.back(), 150.0);
  EXPECT_EQ(micro[1].occupancy.front(), 250.0);
}

}  // namespace
}  // namespace ergopark
