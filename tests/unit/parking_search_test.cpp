#include "sumo/parking_search.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <map>
#include <string>

namespace ergopark::sumo {
namespace {

// Areas on a line: a at 0 m, b at 100 m, c at 300 m, d at 100 m (as far from a as b, listed after it).
double line_distance(const std::string& from, const std::string& to) {
  const std::map<std::string, double> at{{"a", 0}, {"b", 100}, {"c", 300}, {"d", 100}};
  return std::abs(at.at(from) - at.at(to));
}

ParkingSearch search() {
  return ParkingSearch({{"a", {"a", "c", "d", "b"}}, {"c", {"a", "c"}}}, line_distance);
}

TEST(ParkingSearch, ParksUpToCapacityAndCountsEachCar) {
  ParkingSearch s = search();
  s.reset({{"a", 2}, {"b", 1}, {"c", 1}, {"d", 1}});
  EXPECT_TRUE(s.park("a"));
  EXPECT_TRUE(s.park("a"));
  EXPECT_FALSE(s.park("a"));  // full: the third car is not counted
  EXPECT_EQ(s.parked("a"), 2);
  EXPECT_EQ(s.parked("b"), 0);
}

TEST(ParkingSearch, SendsSearchersToTheNearestAreaWithRoomTiesInTheRerouterOrder) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 1}});
  ASSERT_TRUE(s.park("a"));
  // b and d are both 100 m away; the rerouter lists d first.
  EXPECT_EQ(s.next_area("a"), "d");
  ASSERT_TRUE(s.park("d"));
  EXPECT_EQ(s.next_area("a"), "b");
  ASSERT_TRUE(s.park("b"));
  EXPECT_EQ(s.next_area("a"), "c");  // the farthest, the only one left
  ASSERT_TRUE(s.park("c"));
  EXPECT_EQ(s.next_area("a"), std::nullopt);  // all full: the car stays, searching
}

TEST(ParkingSearch, AnAreaWithoutRerouterHasNoAlternativeAndADayStartsEmpty) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 1}});
  ASSERT_TRUE(s.park("b"));
  EXPECT_EQ(s.next_area("b"), std::nullopt);  // no rerouter on b's edge
  s.reset({{"a", 1}, {"b", 3}, {"c", 1}, {"d", 1}});
  EXPECT_EQ(s.parked("b"), 0);
  EXPECT_EQ(s.next_area("c"), "a");
}

TEST(ParkingSearch, AClosedAreaIsSkipped) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 0}});  // d closed by an event
  ASSERT_TRUE(s.park("a"));
  EXPECT_EQ(s.next_area("a"), "b");
}

}  // namespace
}  // namespace ergopark::sumo
