// Ensembles that stop and resume, run in worker processes, and merge batches in order
// (loop/ensemble.hpp, loop/interrupt.hpp; worker processes through EnsembleOptions::workers).
#include "abstract/abstract_plant.hpp"
#include "loop/ensemble.hpp"
#include "loop/interrupt.hpp"
#include "support/paper_ensemble.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using ergopark::abstract::AbstractPlant;
using ergopark::loop::EnsembleOptions;
using ergopark::loop::EnsembleResult;
using ergopark::loop::StepStatistics;
namespace loop = ergopark::loop;
namespace scenario = ergopark::scenario;

using ergopark::test_support::abstract_plants;
using ergopark::test_support::csv;
using ergopark::test_support::ensemble_options;
using ergopark::test_support::paper;

std::string full_csv(std::size_t runs, std::size_t steps, std::uint64_t seed) {
  return csv(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(),
                                ensemble_options(runs, steps, seed, 1)));
}

// The paper's drivers, except that starting run `fail_run` throws (or requests a stop, if `interrupt`).
class StoppingPlant final : public loop::Plant {
 public:
  StoppingPlant(std::uint64_t fail_run, bool interrupt) : inner_(paper().classes), fail_run_(fail_run), interrupt_(interrupt) {}
  void start_run(std::uint64_t run, ergopark::random::Rng& rng) override {
    if (run == fail_run_) {
      if (!interrupt_) throw std::runtime_error("run " + std::to_string(run) + " failed");
      loop::request_stop();
    }
    inner_.start_run(run, rng);
  }
  void step(std::size_t k, std::span<const double> incentive, ergopark::random::Rng& rng,
            const loop::PlantOutput& out) override {
    inner_.step(k, incentive, rng, out);
  }

 private:
  AbstractPlant inner_;
  std::uint64_t fail_run_;
  bool interrupt_;
};

TEST(EnsembleStop, FailureKeepsTheMergedPrefixAndResumes) {
  // 60 runs in batches of 16; run 37 (batch 2) fails on one thread: batches 0 and 1 are merged.
  const std::size_t runs = 60, steps = 15;
  EnsembleOptions o = ensemble_options(runs, steps, 9, 1);
  const EnsembleResult stopped = loop::run_ensemble_until_stopped(
      paper().feedback_loop(), [] { return std::make_unique<StoppingPlant>(37, false); }, paper().signal_layout(), o);
  ASSERT_TRUE(stopped.error);
  EXPECT_FALSE(stopped.complete);
  EXPECT_FALSE(stopped.interrupted);
  EXPECT_EQ(stopped.batches_merged, 2U);
  EXPECT_EQ(stopped.runs_merged, 32U);
  EXPECT_EQ(stopped.stats.count(0), 32U);
  EXPECT_THROW(std::rethrow_exception(stopped.error), std::runtime_error);

  // Resuming from the merged prefix with working plants gives exactly the uninterrupted ensemble.
  o.resume = stopped.stats;
  o.resume_batches = stopped.batches_merged;
  o.threads = 2;
  const EnsembleResult resumed =
      loop::run_ensemble_until_stopped(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o);
  ASSERT_FALSE(resumed.error);
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.runs_merged, runs);
  EXPECT_EQ(csv(resumed.stats), full_csv(runs, steps, 9));
}

TEST(EnsembleStop, StopRequestInterruptsCleanly) {
  loop::clear_stop();
  const EnsembleResult stopped = loop::run_ensemble_until_stopped(
      paper().feedback_loop(), [] { return std::make_unique<StoppingPlant>(20, true); }, paper().signal_layout(),
      ensemble_options(60, 10, 3, 1));
  EXPECT_TRUE(loop::stop_requested());
  loop::clear_stop();
  EXPECT_FALSE(loop::stop_requested());
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_FALSE(stopped.error);
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(stopped.batches_merged, 1U);  // run 20 is in batch 1
  // The all-or-nothing form throws Interrupted.
  EXPECT_THROW(loop::run_ensemble(paper().feedback_loop(), [] { return std::make_unique<StoppingPlant>(5, true); },
                                  paper().signal_layout(), ensemble_options(20, 5, 3, 1)),
               loop::Interrupted);
  loop::clear_stop();
}

TEST(EnsembleStop, InterruptedOnThreadsResumesToTheSameStatistics) {
  // A stop requested in run 150 of 300 while two threads work: whatever prefix of batches got merged,
  // resuming from it reproduces the uninterrupted ensemble bit for bit.
  loop::clear_stop();
  const std::size_t runs = 300, steps = 30;
  EnsembleOptions o = ensemble_options(runs, steps, 4, 2);
  const EnsembleResult stopped = loop::run_ensemble_until_stopped(
      paper().feedback_loop(), [] { return std::make_unique<StoppingPlant>(150, true); }, paper().signal_layout(), o);
  loop::clear_stop();
  ASSERT_TRUE(stopped.interrupted);
  ASSERT_GT(stopped.batches_merged, 0U);
  ASSERT_LT(stopped.batches_merged, o.batches());
  EXPECT_EQ(stopped.stats.count(0), stopped.runs_merged);
  o.resume = stopped.stats;
  o.resume_batches = stopped.batches_merged;
  const EnsembleResult resumed =
      loop::run_ensemble_until_stopped(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o);
  ASSERT_TRUE(resumed.complete);
  EXPECT_EQ(csv(resumed.stats), full_csv(runs, steps, 4));
}

TEST(EnsembleStop, RejectsInconsistentOptions) {
  EnsembleOptions o = ensemble_options(20, 5, 1, 1);
  o.runs_per_batch = 0;
  EXPECT_THROW(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o),
               std::invalid_argument);
  o = ensemble_options(20, 5, 1, 1);
  o.resume = StepStatistics(6, paper().signal_layout().size());  // 6 steps, not 5
  EXPECT_THROW(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o),
               std::invalid_argument);
}

TEST(EnsembleBatches, ResultsDoNotDependOnThreadsButOnBatchComposition) {
  EnsembleOptions o = ensemble_options(40, 20, 5, 1);
  o.runs_per_batch = 7;
  const std::string seven = csv(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o));
  o.threads = 3;
  EXPECT_EQ(csv(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o)), seven);
}

TEST(EnsembleWorkers, ForkedWorkersGiveTheThreadedResultBitForBit) {
  EnsembleOptions o = ensemble_options(40, 20, 12, 1);
  const std::string threaded = csv(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o));
  o.workers = 2;
  EXPECT_EQ(csv(loop::run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), o)), threaded);
}

StepStatistics one_value(double x) {
  StepStatistics s(1, 1);
  s.add(0, std::vector<double>{x});
  return s;
}

TEST(OrderedMerge, HoldsEarlyBatchesUntilTheirPredecessorsArrive) {
  loop::OrderedMerge merge(StepStatistics(1, 1), 0);
  StepStatistics table = one_value(30.0);
  merge.offer(2, table);
  // Held, and no table spare: the caller gets an empty one to size.
  EXPECT_EQ(table.steps(), 0U);
  table = one_value(20.0);
  merge.offer(1, table);
  EXPECT_EQ(merge.next(), 0U);
  EXPECT_EQ(merge.pending(), 2U);
  EXPECT_EQ(merge.total().count(0), 0U);
  table = one_value(10.0);
  merge.offer(0, table);
  EXPECT_EQ(merge.next(), 3U);
  EXPECT_EQ(merge.pending(), 0U);
  // Same as merging in batch order.
  StepStatistics in_order(1, 1);
  for (double x : {10.0, 20.0, 30.0}) in_order.merge(one_value(x));
  EXPECT_EQ(merge.total().raw().mean, in_order.raw().mean);
  EXPECT_EQ(merge.total().raw().m2, in_order.raw().m2);
  EXPECT_EQ(merge.take().count(0), 3U);
}

TEST(OrderedMerge, HandsBackTheTablesOfMergedBatchesInsteadOfAllocating) {
  loop::OrderedMerge merge(StepStatistics(1, 1), 0);
  StepStatistics table = one_value(20.0);
  merge.offer(1, table);  // held; none spare, so the caller sizes an empty one
  EXPECT_TRUE(table.ensure_shape(1, 1));
  EXPECT_EQ(table.count(0), 0U);
  table.add(0, std::vector<double>{10.0});
  merge.offer(0, table);  // merged at once, then batch 1, whose table is kept for reuse
  EXPECT_EQ(table.mean(0, 0), 10.0);  // merged at once: the caller keeps its own table
  EXPECT_FALSE(table.ensure_shape(1, 1));  // its shape: left as it is
  EXPECT_EQ(table.mean(0, 0), 10.0);
  table.clear();
  table.add(0, std::vector<double>{40.0});
  merge.offer(3, table);  // held: the caller gets batch 1's table back, as it was
  EXPECT_EQ(table.mean(0, 0), 20.0);
  EXPECT_EQ(merge.total().count(0), 2U);
  EXPECT_EQ(merge.pending(), 1U);
}

// From nothing, the first batch's table becomes the total: bit for bit what merging it into a table of
// nothing gives (also for values whose merge could round: thirds, -0, 1e150s), and a merge that took no
// batch still hands back a table of its shape.
TEST(OrderedMerge, FromNothingTheFirstBatchIsTheTotalAsMergingWouldGiveIt) {
  StepStatistics first(2, 2), second(2, 2);
  for (double x : {1.0 / 3.0, 2.0 / 3.0, 1e150}) {
    first.add(0, std::vector<double>{x, -x});
    first.add(1, std::vector<double>{x * 7.0, 0.1});
    second.add(0, std::vector<double>{x + 1.0, -0.0});
  }
  StepStatistics merged(2, 2);
  merged.merge(first);
  merged.merge(second);

  loop::OrderedMerge merge(2, 2);
  EXPECT_EQ(merge.take().steps(), 2U);  // nothing in: a table of nothing of the merge's shape
  loop::OrderedMerge from_nothing(2, 2);
  StepStatistics table = first;
  from_nothing.offer(0, table);
  EXPECT_EQ(table.steps(), 0U);  // it became the total: the caller sizes a new one
  table = second;
  from_nothing.offer(1, table);
  const std::vector<double> total = loop::serialise(from_nothing.take()), expected = loop::serialise(merged);
  ASSERT_EQ(total.size(), expected.size());
  EXPECT_EQ(std::memcmp(total.data(), expected.data(), total.size() * sizeof(double)), 0);  // bits, not ==
}

}  // namespace
