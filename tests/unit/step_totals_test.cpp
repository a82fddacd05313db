// The SUMO plant's metrics (sumo/step_totals.hpp): which a plant reports, and the new ones' values.
#include "sumo/step_totals.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace ergopark::sumo {
namespace {

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

double value(const std::vector<std::pair<std::string, double>>& metrics, const std::string& name) {
  const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const auto& m) { return m.first == name; });
  EXPECT_NE(it, metrics.end()) << name;
  return it == metrics.end() ? 0.0 : it->second;
}

// Without persons and chargers the per-location, per-line and charger metrics are left out, not 0.
TEST(StepMetrics, OptionalMetricsOnlyWhereThePlantMeasuresThem) {
  const MetricShape plain{{"s1", "city"}, {"L1"}, false, false};
  const std::vector<std::string> names = metric_names(plain);
  EXPECT_TRUE(has(names, "energy_charged_kwh"));
  for (const char* name : {"charger_occupancy", "ev_queue", "mean_door_to_door_min.s1", "bus_load_max.L1"})
    EXPECT_FALSE(has(names, name)) << name;
  const std::vector<std::string> all = metric_names(MetricShape{{"s1", "city"}, {"L1", "L2"}, true, true});
  EXPECT_EQ(all.size(), names.size() + 2 + 2 + 4);
  for (const char* name : {"charger_occupancy", "ev_queue", "mean_door_to_door_min.s1", "mean_door_to_door_min.city",
                           "bus_load_max.L2", "bus_load_mean.L1"})
    EXPECT_TRUE(has(all, name)) << name;
}

// By hand: 4 chargers over a 1000 s step, 3000 charger-seconds in use = 0.75; 500 car-seconds waiting =
// 0.5 cars on average; 2 trips to s1 of 600 and 1200 s = 15 min; a line's bus 100 s with 1500
// person-seconds = 15 aboard on average.
TEST(StepMetrics, ChargersDoorToDoorAndBusLinesByHand) {
  const MetricShape shape{{"s1", "city"}, {"L1"}, true, true};
  StepTotals t(1, 2, 1);
  t.duration_s = 1000.0;
  t.chargers = 4.0;
  t.charger_s = 3000.0;
  t.ev_queue_s = 500.0;
  t.trip_s_by_choice = {1800.0, 0.0};
  t.trips_by_choice = {2.0, 0.0};
  t.bus_s_by_line = {100.0};
  t.bus_person_s_by_line = {1500.0};
  t.bus_load_max_by_line = {22.0};
  const auto metrics = step_metrics(t, shape);
  ASSERT_EQ(metrics.size(), metric_names(shape).size());
  EXPECT_DOUBLE_EQ(value(metrics, "charger_occupancy"), 0.75);
  EXPECT_DOUBLE_EQ(value(metrics, "ev_queue"), 0.5);
  EXPECT_DOUBLE_EQ(value(metrics, "mean_door_to_door_min.s1"), 15.0);
  EXPECT_DOUBLE_EQ(value(metrics, "mean_door_to_door_min.city"), 0.0);  // nobody arrived: 0, as the other means
  EXPECT_DOUBLE_EQ(value(metrics, "bus_load_mean.L1"), 15.0);
  EXPECT_DOUBLE_EQ(value(metrics, "bus_load_max.L1"), 22.0);
}

}  // namespace
}  // namespace ergopark::sumo
