// Day-to-day learning of measured attributes (choice/learning.hpp).
#include "choice/learning.hpp"
#include "choice/population.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ergopark::choice {
namespace {

TEST(Learning, SmoothingMovesThePreviousValueTowardsTheMeasurement) {
  EXPECT_DOUBLE_EQ(smoothed(20.0, 30.0, 0.5), 25.0);
  EXPECT_DOUBLE_EQ(smoothed(20.0, 30.0, 1.0), 30.0);
  EXPECT_DOUBLE_EQ(smoothed(20.0, 30.0, 0.25), 22.5);
}

// One suburb and the City; a class weighing travel time -0.5 a minute, 20 min initially at both.
DriverClass learning_class(double smoothing) {
  DriverClass c;
  c.name = "commuters";
  c.count = 10;
  c.incentive_weight = {1.0};
  c.attribute_utility = {-10.0, -10.0};
  c.measured.push_back(MeasuredAttribute{Measure::travel_time_min, smoothing, {-0.5, -0.5}, {20.0, 20.0}});
  return c;
}

TEST(Learning, ShiftIsTheWeightTimesTheLearnedChangeAndUnmeasuredLocationsKeepTheirValue) {
  const std::vector<DriverClass> classes{learning_class(0.5), DriverClass{"fixed", 5, {1.0}, {0.0, 0.0}, 0.0, {}, {}, {}}};
  Learning learning(classes);
  for (std::size_t c = 0; c < 2; ++c)
    for (double shift : learning.utility_shift(c)) EXPECT_EQ(shift, 0.0);  // initial values: no change
  // Day 0: 4 commuters took 120 min to the suburb in all (30 each); nobody's trip to the City ended.
  learning.end_day(Measure::travel_time_min, std::vector<double>{120.0, 0.0}, std::vector<double>{4.0, 0.0});
  // value = 0.5 * 20 + 0.5 * 30 = 25; shift = -0.5 * (25 - 20).
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[0], -2.5);
  EXPECT_EQ(learning.utility_shift(0)[1], 0.0);
  for (double shift : learning.utility_shift(1)) EXPECT_EQ(shift, 0.0);  // a class without measured attributes
  // Day 1: 40 min each: value = 0.5 * 25 + 0.5 * 40 = 32.5.
  learning.end_day(Measure::travel_time_min, std::vector<double>{80.0, 0.0}, std::vector<double>{2.0, 0.0});
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[0], -0.5 * 12.5);
}

TEST(Learning, NewClassesKeepWhatWasLearned) {
  Learning learning(std::vector<DriverClass>{learning_class(1.0)});
  learning.end_day(Measure::travel_time_min, std::vector<double>{30.0, 15.0}, std::vector<double>{1.0, 1.0});
  DriverClass changed = learning_class(1.0);
  changed.measured[0].weight = {-1.0, -1.0};  // an event: time weighs twice as much from now on
  learning.adopt(std::vector<DriverClass>{changed});
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[0], -10.0);
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[1], 5.0);
}

// charge_kwh (the energy electric cars took where they chose to park) is learned apart from travel
// time: each measure updates only its own attribute. Weight +0.2 a kWh: charging attracts.
TEST(Learning, ChargeKwhIsLearnedApartFromTravelTime) {
  DriverClass c = learning_class(1.0);
  c.measured.push_back(MeasuredAttribute{Measure::charge_kwh, 0.5, {0.2, 0.2}, {20.0, 0.0}});
  Learning learning(std::vector<DriverClass>{c});
  // Day 0: 3 electric cars that chose the suburb took 15 kWh in all (5 each: they queued for chargers),
  // 2 that chose the City none.
  learning.end_day(Measure::charge_kwh, std::vector<double>{15.0, 0.0}, std::vector<double>{3.0, 2.0});
  // suburb: 0.5 * 20 + 0.5 * 5 = 12.5, shift 0.2 * (12.5 - 20) = -1.5; the City stays at 0 kWh.
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[0], -1.5);
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[1], 0.0);
  // Travel time next: 30 min at the suburb (weight -0.5, from 20): -5 more; the charge stays learned.
  learning.end_day(Measure::travel_time_min, std::vector<double>{30.0, 0.0}, std::vector<double>{1.0, 0.0});
  EXPECT_DOUBLE_EQ(learning.utility_shift(0)[0], -1.5 - 5.0);
}

// The shift enters the draw: a large enough one sends every driver to the City.
TEST(Learning, ShiftedUtilitiesDecideTheDraw) {
  const std::vector<DriverClass> classes{learning_class(1.0)};
  random::Rng taste = random::make_rng(1, 0);
  const Population population(classes, taste);
  random::Rng rng = random::make_rng(2, 0);
  const std::vector<double> offer{0.0};
  const std::vector<double> shift{-100.0, 0.0};
  for (std::size_t driver = 0; driver < 10; ++driver) {
    EXPECT_EQ(population.sample_driver(driver, offer, rng, shift), 1U);
    EXPECT_EQ(population.sample_driver(driver, offer, rng, std::vector<double>{0.0, -100.0}), 0U);
  }
}

}  // namespace
}  // namespace ergopark::choice
