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

TEST(ParkingSearch, ClaimsUpToCapacityAndCountsEachCarThatGetsIn) {
  ParkingSearch s = search();
  s.reset({{"a", 2}, {"b", 1}, {"c", 1}, {"d", 1}});
  EXPECT_TRUE(s.claim("a"));
  EXPECT_TRUE(s.claim("a"));
  EXPECT_FALSE(s.claim("a"));  // every space held: the third car gets none
  EXPECT_EQ(s.parked("a"), 0);  // held, not yet in
  s.enter("a");
  EXPECT_EQ(s.parked("a"), 1);
  s.release("a");  // the other gave up in the queue: its space is free again
  EXPECT_TRUE(s.claim("a"));
  EXPECT_EQ(s.parked("b"), 0);
}

// Cars through an area's entrance one per kEntranceHeadwayS, first come first in; a car whose turn
// would come after its deadline takes no turn, so the one behind it is not held up by it.
TEST(ParkingSearch, TheEntranceTakesOneCarPerHeadwayInArrivalOrder) {
  ParkingSearch s = search();
  s.reset({{"a", 10}, {"b", 1}, {"c", 1}, {"d", 1}});
  const double h = ParkingSearch::kEntranceHeadwayS;
  const double never = 1e9;
  EXPECT_DOUBLE_EQ(*s.queue("a", 100.0, never), 100.0);  // a free entrance: in at once
  EXPECT_DOUBLE_EQ(*s.queue("a", 101.0, never), 100.0 + h);
  EXPECT_DOUBLE_EQ(*s.queue("a", 101.0, never), 100.0 + 2 * h);
  EXPECT_EQ(s.queue("a", 102.0, 100.0 + 2 * h), std::nullopt);  // its turn would come too late
  EXPECT_DOUBLE_EQ(*s.queue("a", 102.0, never), 100.0 + 3 * h);  // the next is served as if it were not there
  EXPECT_DOUBLE_EQ(*s.queue("a", 500.0, never), 500.0);  // the queue has cleared
  EXPECT_DOUBLE_EQ(*s.queue("b", 102.0, never), 102.0);  // each area has its own entrance
  s.reset({{"a", 10}, {"b", 1}, {"c", 1}, {"d", 1}});
  EXPECT_DOUBLE_EQ(*s.queue("a", 50.0, never), 50.0);  // a new day: the entrance is free
}

TEST(ParkingSearch, SendsSearchersToTheNearestAreaWithRoomTiesInTheRerouterOrder) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 1}});
  ASSERT_TRUE(s.claim("a"));
  // b and d are both 100 m away; the rerouter lists d first.
  EXPECT_EQ(s.next_area("a"), "d");
  ASSERT_TRUE(s.claim("d"));
  EXPECT_EQ(s.next_area("a"), "b");
  ASSERT_TRUE(s.claim("b"));
  EXPECT_EQ(s.next_area("a"), "c");  // the farthest, the only one left
  ASSERT_TRUE(s.claim("c"));
  EXPECT_EQ(s.next_area("a"), std::nullopt);  // all full: the car stays, searching
}

TEST(ParkingSearch, AnAreaWithoutRerouterHasNoAlternativeAndADayStartsEmpty) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 1}});
  ASSERT_TRUE(s.claim("b"));
  EXPECT_EQ(s.next_area("b"), std::nullopt);  // no rerouter on b's edge
  s.reset({{"a", 1}, {"b", 3}, {"c", 1}, {"d", 1}});
  EXPECT_EQ(s.parked("b"), 0);
  EXPECT_EQ(s.next_area("c"), "a");
}

TEST(ParkingSearch, AClosedAreaIsSkipped) {
  ParkingSearch s = search();
  s.reset({{"a", 1}, {"b", 1}, {"c", 1}, {"d", 0}});  // d closed by an event
  ASSERT_TRUE(s.claim("a"));
  EXPECT_EQ(s.next_area("a"), "b");
}

}  // namespace
}  // namespace ergopark::sumo
