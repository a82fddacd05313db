// Streaming per-step statistics across runs (loop/step_statistics.hpp).
#include "loop/step_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using ergopark::loop::StepStatistics;
using ergopark::loop::deserialise;
using ergopark::loop::serialise;

constexpr std::size_t kSteps = 3, kSignals = 2, kRuns = 11;

// Run r's value of signal s at step k: irregular, with a large offset on signal 1 to catch a naive
// sum-of-squares variance.
double value(std::size_t run, std::size_t step, std::size_t signal) {
  const double r = static_cast<double>(run), k = static_cast<double>(step);
  return signal == 0 ? std::sin(1.7 * r + k) * (k + 1.0) : 1e6 + std::cos(0.9 * r * (k + 1.0));
}

std::vector<double> row_of(std::size_t run, std::size_t step) {
  std::vector<double> row;
  for (std::size_t s = 0; s < kSignals; ++s) row.push_back(value(run, step, s));
  return row;
}

StepStatistics over_runs(std::size_t first, std::size_t end) {
  StepStatistics stats(kSteps, kSignals);
  for (std::size_t run = first; run < end; ++run)
    for (std::size_t k = 0; k < kSteps; ++k) stats.add(k, row_of(run, k));
  return stats;
}

struct Direct {
  double mean, std, min, max;
};

// Two-pass mean and sample standard deviation (n - 1), min and max, straight from the values.
Direct direct(std::size_t step, std::size_t signal, std::size_t first, std::size_t end) {
  std::vector<double> v;
  for (std::size_t run = first; run < end; ++run) v.push_back(value(run, step, signal));
  double mean = 0.0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double std = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return {mean, std, *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

void expect_matches_direct(const StepStatistics& stats, std::size_t first, std::size_t end) {
  for (std::size_t k = 0; k < kSteps; ++k) {
    EXPECT_EQ(stats.count(k), end - first);
    for (std::size_t s = 0; s < kSignals; ++s) {
      const Direct d = direct(k, s, first, end);
      const double scale = std::max(1.0, std::abs(d.mean));
      EXPECT_NEAR(stats.mean(k, s), d.mean, 1e-12 * scale) << k << "," << s;
      EXPECT_NEAR(stats.stddev(k, s), d.std, 1e-9) << k << "," << s;
      EXPECT_EQ(stats.min(k, s), d.min);
      EXPECT_EQ(stats.max(k, s), d.max);
    }
  }
}

TEST(StepStatistics, AddMatchesDirectComputation) {
  const StepStatistics stats = over_runs(0, kRuns);
  EXPECT_EQ(stats.steps(), kSteps);
  EXPECT_EQ(stats.signals(), kSignals);
  expect_matches_direct(stats, 0, kRuns);
}

TEST(StepStatistics, KnownSmallSample) {
  StepStatistics stats(1, 1);
  for (double x : {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0}) stats.add(0, std::vector<double>{x});
  EXPECT_DOUBLE_EQ(stats.mean(0, 0), 5.0);
  EXPECT_DOUBLE_EQ(stats.stddev(0, 0), std::sqrt(32.0 / 7.0));  // sum of squares 32, n - 1 = 7
  EXPECT_EQ(stats.min(0, 0), 2.0);
  EXPECT_EQ(stats.max(0, 0), 9.0);
}

TEST(StepStatistics, SingleRunHasZeroStd) {
  const StepStatistics stats = over_runs(4, 5);
  for (std::size_t k = 0; k < kSteps; ++k) {
    EXPECT_EQ(stats.stddev(k, 0), 0.0);
    EXPECT_EQ(stats.mean(k, 1), value(4, k, 1));
    EXPECT_EQ(stats.min(k, 0), stats.max(k, 0));
  }
}

TEST(StepStatistics, MergingInPiecesEqualsOnePass) {
  const StepStatistics one_pass = over_runs(0, kRuns);
  for (const std::vector<std::size_t>& cuts :
       {std::vector<std::size_t>{0, 5, kRuns}, std::vector<std::size_t>{0, 1, 2, 3, kRuns},
        std::vector<std::size_t>{0, 10, kRuns}, std::vector<std::size_t>{0, 4, 4, 8, kRuns}}) {
    StepStatistics merged(kSteps, kSignals);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) merged.merge(over_runs(cuts[i], cuts[i + 1]));
    for (std::size_t k = 0; k < kSteps; ++k) {
      EXPECT_EQ(merged.count(k), kRuns);
      for (std::size_t s = 0; s < kSignals; ++s) {
        const double scale = std::max(1.0, std::abs(one_pass.mean(k, s)));
        EXPECT_NEAR(merged.mean(k, s), one_pass.mean(k, s), 1e-12 * scale);
        // Rounding scales with the data's magnitude (1e6 on signal 1), hence the same scale for the std.
        EXPECT_NEAR(merged.stddev(k, s), one_pass.stddev(k, s), 1e-12 * scale);
        EXPECT_EQ(merged.min(k, s), one_pass.min(k, s));
        EXPECT_EQ(merged.max(k, s), one_pass.max(k, s));
      }
    }
  }
}

TEST(StepStatistics, MergeWithEmptyChangesNothing) {
  StepStatistics stats = over_runs(0, 6);
  const StepStatistics before = stats;
  stats.merge(StepStatistics(kSteps, kSignals));
  EXPECT_EQ(stats.raw().mean, before.raw().mean);
  EXPECT_EQ(stats.raw().m2, before.raw().m2);
  StepStatistics empty(kSteps, kSignals);
  empty.merge(before);
  EXPECT_EQ(empty.raw().mean, before.raw().mean);
  EXPECT_EQ(empty.raw().m2, before.raw().m2);
  EXPECT_EQ(empty.raw().count, before.raw().count);
}

TEST(StepStatistics, MergeRejectsOtherShapes) {
  StepStatistics stats(kSteps, kSignals);
  EXPECT_THROW(stats.merge(StepStatistics(kSteps + 1, kSignals)), std::invalid_argument);
  EXPECT_THROW(stats.merge(StepStatistics(kSteps, kSignals + 1)), std::invalid_argument);
}

TEST(StepStatistics, StepsCanHaveDifferentCounts) {
  StepStatistics stats(2, 1);
  stats.add(0, std::vector<double>{1.0});
  stats.add(0, std::vector<double>{3.0});
  stats.add(1, std::vector<double>{10.0});
  EXPECT_EQ(stats.count(0), 2U);
  EXPECT_EQ(stats.count(1), 1U);
  EXPECT_EQ(stats.mean(0, 0), 2.0);
  EXPECT_EQ(stats.mean(1, 0), 10.0);
  StepStatistics other(2, 1);
  other.add(1, std::vector<double>{20.0});
  stats.merge(other);
  EXPECT_EQ(stats.count(0), 2U);
  EXPECT_EQ(stats.count(1), 2U);
  EXPECT_DOUBLE_EQ(stats.mean(1, 0), 15.0);
  EXPECT_DOUBLE_EQ(stats.stddev(1, 0), std::sqrt(50.0));
}

TEST(StepStatistics, ClearResets) {
  StepStatistics stats = over_runs(0, kRuns);
  stats.clear();
  for (std::size_t k = 0; k < kSteps; ++k) EXPECT_EQ(stats.count(k), 0U);
  for (std::size_t run = 0; run < 3; ++run)
    for (std::size_t k = 0; k < kSteps; ++k) stats.add(k, row_of(run, k));
  expect_matches_direct(stats, 0, 3);
}

TEST(StepStatistics, FlatRoundTripIsBitExact) {
  const StepStatistics stats = over_runs(0, kRuns);
  StepStatistics copy(kSteps, kSignals);
  copy.add(0, row_of(99, 0));  // read_flat overwrites whatever the table held
  copy.read_flat(serialise(stats));
  EXPECT_EQ(copy.raw().count, stats.raw().count);
  EXPECT_EQ(copy.raw().mean, stats.raw().mean);
  EXPECT_EQ(copy.raw().m2, stats.raw().m2);
  EXPECT_EQ(copy.raw().min, stats.raw().min);
  EXPECT_EQ(copy.raw().max, stats.raw().max);
  for (std::size_t k = 0; k < kSteps; ++k) EXPECT_EQ(copy.stddev(k, 1), stats.stddev(k, 1));
  std::vector<double> bad = serialise(stats);
  bad.pop_back();
  EXPECT_THROW(copy.read_flat(bad), std::invalid_argument);
  EXPECT_THROW(deserialise(kSteps + 1, kSignals, serialise(stats)), std::invalid_argument);
}

}  // namespace

namespace {

// The rows of runs [first, end): run r's row is {r, 10 r}.
StepStatistics rows_of(std::size_t first, std::size_t end) {
  StepStatistics stats(kSteps, kSignals);
  for (std::size_t run = first; run < end; ++run)
    stats.add_run(run, std::vector<double>{static_cast<double>(run), 10.0 * static_cast<double>(run)});
  return stats;
}

TEST(StepStatistics, RunRowsMergeInRunOrderAndTravelInTheFlatArray) {
  StepStatistics total = rows_of(0, 3);
  total.merge(rows_of(3, 5));
  ASSERT_EQ(total.runs(), 5U);
  EXPECT_EQ(total.first_run(), 0U);
  EXPECT_EQ(total.run_columns(), 2U);
  for (std::size_t r = 0; r < 5; ++r) EXPECT_EQ(total.run_means(r)[1], 10.0 * static_cast<double>(r));
  // A merge into an empty table takes the other's rows and where they start.
  StepStatistics empty(kSteps, kSignals);
  empty.merge(rows_of(7, 9));
  EXPECT_EQ(empty.first_run(), 7U);
  EXPECT_EQ(empty.runs(), 2U);
  // Rows that do not follow on are refused, and leave the table as it was.
  EXPECT_THROW(total.merge(rows_of(6, 7)), std::invalid_argument);
  EXPECT_THROW(total.add_run(9, std::vector<double>{1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(total.add_run(5, std::vector<double>{1.0}), std::invalid_argument);
  EXPECT_EQ(total.runs(), 5U);
  // Bit-exact through the flat array, whose size says how many rows it holds.
  const std::vector<double> flat = serialise(total);
  EXPECT_EQ(flat.size(), StepStatistics::flat_size(kSteps, kSignals, 2, 5));
  const StepStatistics copy = deserialise(kSteps, kSignals, flat);
  EXPECT_EQ(copy.raw().run_means, total.raw().run_means);
  EXPECT_EQ(copy.first_run(), 0U);
  std::vector<double> cut(flat.begin(), flat.end() - 1);
  EXPECT_THROW(deserialise(kSteps, kSignals, cut), std::invalid_argument);
  // clear() drops the rows too: a reused batch table starts empty.
  total.clear();
  EXPECT_EQ(total.runs(), 0U);
}

}  // namespace
