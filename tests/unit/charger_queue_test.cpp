// A car park's charge points (sumo/charger_queue.hpp): first come, first served.
#include "sumo/charger_queue.hpp"

#include <gtest/gtest.h>

namespace ergopark::sumo {
namespace {

TEST(ChargerQueue, CarsTakeFreeChargersThenWaitInOrderOfArrival) {
  ChargerQueue lot(2);
  EXPECT_TRUE(lot.arrive("a"));
  EXPECT_TRUE(lot.arrive("b"));
  EXPECT_FALSE(lot.arrive("c"));  // both in use: c waits, then d behind it
  EXPECT_FALSE(lot.arrive("d"));
  EXPECT_EQ(lot.in_use(), 2);
  EXPECT_EQ(lot.waiting(), 2U);
  // b is full: its charger goes to c, who came first; d still waits.
  EXPECT_EQ(lot.release("b"), std::optional<std::string>("c"));
  EXPECT_EQ(lot.charging(), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(lot.waiting(), 1U);
  // d leaves without charging; then a frees a charger nobody waits for.
  lot.withdraw("d");
  EXPECT_EQ(lot.release("a"), std::nullopt);
  EXPECT_EQ(lot.in_use(), 1);
  EXPECT_EQ(lot.waiting(), 0U);
  EXPECT_TRUE(lot.arrive("e"));  // a free charger at once
}

// A car that leaves the queue from its middle keeps the order of those around it.
TEST(ChargerQueue, WithdrawingFromTheMiddleKeepsTheOrder) {
  ChargerQueue lot(1);
  EXPECT_TRUE(lot.arrive("a"));
  for (const char* car : {"b", "c", "d"}) EXPECT_FALSE(lot.arrive(car));
  lot.withdraw("c");
  EXPECT_EQ(lot.waiting(), 2U);
  EXPECT_EQ(lot.release("a"), std::optional<std::string>("b"));
  EXPECT_EQ(lot.release("b"), std::optional<std::string>("d"));
  EXPECT_EQ(lot.release("d"), std::nullopt);
}

// clear() (a fresh day) frees every charger and empties the queue.
TEST(ChargerQueue, ClearFreesEveryChargerAndEmptiesTheQueue) {
  ChargerQueue lot(2);
  for (const char* car : {"a", "b", "c"}) lot.arrive(car);
  lot.clear();
  EXPECT_EQ(lot.in_use(), 0);
  EXPECT_EQ(lot.waiting(), 0U);
  EXPECT_TRUE(lot.arrive("c"));  // yesterday's queue is gone: c takes a charger at once
  EXPECT_TRUE(lot.arrive("d"));
  EXPECT_FALSE(lot.arrive("e"));
}

TEST(ChargerQueue, OneChargerServesAQueueOneByOne) {
  ChargerQueue lot(1);
  EXPECT_TRUE(lot.arrive("a"));
  for (const char* car : {"b", "c", "d"}) EXPECT_FALSE(lot.arrive(car));
  EXPECT_EQ(lot.release("a"), std::optional<std::string>("b"));
  EXPECT_EQ(lot.release("b"), std::optional<std::string>("c"));
  EXPECT_FALSE(lot.arrive("e"));  // behind d
  EXPECT_EQ(lot.release("c"), std::optional<std::string>("d"));
  EXPECT_EQ(lot.release("d"), std::optional<std::string>("e"));
  EXPECT_EQ(lot.waiting(), 0U);
}

}  // namespace
}  // namespace ergopark::sumo
