// The flat per-step signal row and its named blocks (loop/signals.hpp).
#include "loop/signals.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <string>
#include <vector>

namespace {

using ergopark::loop::SignalLayout;

SignalLayout example() { return SignalLayout({"north", "south"}, "centre", {"ev", "ice"}, {"queue", "delay_s"}); }

TEST(SignalLayout, NamesInBlockOrder) {
  const SignalLayout layout = example();
  const std::vector<std::string> expected = {
      "incentive.north", "incentive.south", "error.north", "error.south",
      "occupancy.north", "occupancy.south", "occupancy.centre",
      "choices.ev.north", "choices.ev.south", "choices.ev.centre",
      "choices.ice.north", "choices.ice.south", "choices.ice.centre",
      "swing.north", "swing.south",
      "metric.queue", "metric.delay_s"};
  EXPECT_EQ(layout.names(), expected);
  EXPECT_EQ(layout.size(), expected.size());
  EXPECT_EQ(layout.num_suburbs(), 2U);
  EXPECT_EQ(layout.num_locations(), 3U);
  EXPECT_EQ(layout.num_classes(), 2U);
  EXPECT_EQ(layout.num_metrics(), 2U);
  EXPECT_EQ(layout.locations(), (std::vector<std::string>{"north", "south", "centre"}));
  EXPECT_EQ(layout.suburbs(), (std::vector<std::string>{"north", "south"}));
  EXPECT_EQ(layout.classes(), (std::vector<std::string>{"ev", "ice"}));
  EXPECT_EQ(layout.metrics(), (std::vector<std::string>{"queue", "delay_s"}));
}

// Each block's span must cover exactly the row entries whose names carry the block's prefix.
void expect_block(const SignalLayout& layout, std::span<double> row, std::span<double> block, const std::string& prefix,
                  std::size_t size) {
  ASSERT_EQ(block.size(), size) << prefix;
  const auto first = static_cast<std::size_t>(block.data() - row.data());
  for (std::size_t i = 0; i < block.size(); ++i) {
    EXPECT_EQ(layout.names()[first + i].rfind(prefix, 0), 0U) << layout.names()[first + i] << " in block " << prefix;
    EXPECT_EQ(block[i], static_cast<double>(first + i));  // the row holds each entry's own index
  }
}

TEST(SignalLayout, BlockSpansMatchTheNames) {
  const SignalLayout layout = example();
  std::vector<double> storage(layout.size());
  std::iota(storage.begin(), storage.end(), 0.0);
  const std::span<double> row(storage);
  expect_block(layout, row, layout.incentive(row), "incentive.", 2);
  expect_block(layout, row, layout.error(row), "error.", 2);
  expect_block(layout, row, layout.occupancy(row), "occupancy.", 3);
  expect_block(layout, row, layout.choices(row), "choices.", 6);
  expect_block(layout, row, layout.swing(row), "swing.", 2);
  expect_block(layout, row, layout.metrics(row), "metric.", 2);
  // choices are classes x locations, row-major.
  EXPECT_EQ(layout.names()[static_cast<std::size_t>(layout.choices(row).data() - row.data()) + 1 * 3 + 2],
            "choices.ice.centre");
  // Writing through a block lands in the named entry.
  layout.error(row)[1] = -7.0;
  EXPECT_EQ(storage[3], -7.0);
  EXPECT_EQ(layout.names()[3], "error.south");
}

TEST(SignalLayout, WithoutMetrics) {
  const SignalLayout layout({"suburb1", "suburb2"}, "city", {"electric", "combustion"}, {});
  EXPECT_EQ(layout.size(), 2U + 2U + 3U + 6U + 2U);
  std::vector<double> storage(layout.size());
  EXPECT_TRUE(layout.metrics(storage).empty());
  EXPECT_EQ(layout.names().back(), "swing.suburb2");
}

}  // namespace
