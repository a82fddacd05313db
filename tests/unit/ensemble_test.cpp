// Monte Carlo ensembles: thread-count independence, seeding, replay and error propagation (loop/ensemble.hpp).
#include "abstract/abstract_plant.hpp"
#include "loop/ensemble.hpp"
#include "support/paper_ensemble.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using ergopark::abstract::AbstractPlant;
using ergopark::loop::EnsembleOptions;
using ergopark::loop::PlantFactory;
using ergopark::loop::run_ensemble;
using ergopark::loop::StepStatistics;
namespace scenario = ergopark::scenario;

using ergopark::test_support::abstract_plants;
using ergopark::test_support::csv;
using ergopark::test_support::paper;

StepStatistics run_paper(std::size_t runs, std::size_t steps, std::uint64_t seed, std::size_t threads) {
  return run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(),
                      ergopark::test_support::ensemble_options(runs, steps, seed, threads));
}

TEST(Ensemble, BitIdenticalForAnyNumberOfThreads) {
  // 40 runs = batches of 16, 16 and 8: with 3 or 4 threads batches finish out of order.
  const std::string one = csv(run_paper(40, 50, 11, 1));
  for (std::size_t threads : {2U, 3U, 4U}) EXPECT_EQ(csv(run_paper(40, 50, 11, threads)), one) << threads << " threads";
  // The raw state too, which the CSV prints rounded.
  const auto a = run_paper(40, 50, 11, 1).raw(), b = run_paper(40, 50, 11, 3).raw();
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.m2, b.m2);
}

TEST(Ensemble, CountsEveryRunAtEveryStep) {
  const StepStatistics stats = run_paper(37, 20, 3, 2);
  ASSERT_EQ(stats.steps(), 20U);
  ASSERT_EQ(stats.signals(), paper().signal_layout().size());
  for (std::size_t k = 0; k < 20; ++k) EXPECT_EQ(stats.count(k), 37U);
  // Every run places all 100 drivers somewhere: the occupancies' means add up to 100.
  const auto layout = paper().signal_layout();
  const auto& names = layout.names();
  for (std::size_t k = 0; k < 20; ++k) {
    double total = 0.0;
    for (std::size_t s = 0; s < names.size(); ++s)
      if (names[s].rfind("occupancy.", 0) == 0) total += stats.mean(k, s);
    EXPECT_NEAR(total, 100.0, 1e-9) << k;
  }
}

TEST(Ensemble, SeedsMatter) {
  EXPECT_EQ(csv(run_paper(20, 30, 5, 2)), csv(run_paper(20, 30, 5, 2)));
  EXPECT_NE(csv(run_paper(20, 30, 5, 2)), csv(run_paper(20, 30, 6, 2)));
}

TEST(Ensemble, EachRunReplaysAlone) {
  // Run r draws only from make_rng(seed, r): replaying every run on its own and accumulating gives the
  // ensemble's statistics (up to the order of floating-point merging) and exactly its min and max.
  const std::size_t runs = 20, steps = 25;
  const std::uint64_t seed = 4;
  const StepStatistics ensemble = run_paper(runs, steps, seed, 2);
  const auto layout = paper().signal_layout();
  const auto loop = paper().feedback_loop();
  StepStatistics replay(steps, layout.size());
  for (std::size_t run = 0; run < runs; ++run) {
    AbstractPlant plant(paper().classes);
    ergopark::random::Rng rng = ergopark::random::make_rng(seed, run);
    loop.simulate(run, steps, plant, rng, layout, [&](std::size_t k, std::span<const double> row) { replay.add(k, row); });
  }
  for (std::size_t k = 0; k < steps; ++k)
    for (std::size_t s = 0; s < layout.size(); ++s) {
      EXPECT_NEAR(ensemble.mean(k, s), replay.mean(k, s), 1e-12 * std::max(1.0, std::abs(replay.mean(k, s))));
      EXPECT_NEAR(ensemble.stddev(k, s), replay.stddev(k, s), 1e-10 * std::max(1.0, replay.stddev(k, s)));
      EXPECT_EQ(ensemble.min(k, s), replay.min(k, s));
      EXPECT_EQ(ensemble.max(k, s), replay.max(k, s));
    }
}

// Each run's row is its own window means, computed here from a replay of the run alone: every signal's
// mean over steps [window_from, steps) and each suburb's mean (y - r)^2; and the rows are the same bits on
// any number of threads and on worker processes (runs.csv's promise).
TEST(Ensemble, RunRowsAreEachRunsWindowMeansWhateverRunsThem) {
  const std::size_t runs = 37, steps = 24, from = 10;
  EnsembleOptions o = ergopark::test_support::ensemble_options(runs, steps, 9, 1);
  o.window_from = from;
  const auto layout = paper().signal_layout();
  const auto loop = paper().feedback_loop();
  const StepStatistics one = run_ensemble(loop, abstract_plants(), layout, o);
  ASSERT_EQ(one.runs(), runs);
  ASSERT_EQ(one.first_run(), 0U);
  const std::size_t m = paper().suburbs.size();
  ASSERT_EQ(one.run_columns(), layout.size() + m);  // the paper's City has no reference
  for (std::size_t run : {0U, 16U, 36U}) {
    AbstractPlant plant(paper().classes);
    ergopark::random::Rng rng = ergopark::random::make_rng(9, run);
    std::vector<double> sums(layout.size() + m, 0.0);
    loop.simulate(run, steps, plant, rng, layout, [&](std::size_t k, std::span<const double> row) {
      if (k < from) return;
      for (std::size_t s = 0; s < layout.size(); ++s) sums[s] += row[s];
      for (std::size_t j = 0; j < m; ++j) {
        const double e = row[2 * m + j] - loop.references_at(k)[j];
        sums[layout.size() + j] += e * e;
      }
    });
    for (std::size_t c = 0; c < sums.size(); ++c)
      EXPECT_NEAR(one.run_means(run)[c], sums[c] / static_cast<double>(steps - from),
                  1e-12 * std::max(1.0, std::abs(sums[c]))) << "run " << run << " column " << c;
  }
  o.threads = 3;
  EXPECT_EQ(run_ensemble(loop, abstract_plants(), layout, o).raw().run_means, one.raw().run_means);
  o.workers = 2;
  EXPECT_EQ(run_ensemble(loop, abstract_plants(), layout, o).raw().run_means, one.raw().run_means);
}

// Progress counts finished steps (of runs x steps): once per finished run by default, after every step with
// progress_every_step. Calls may come from several threads at once, so only the set of values is checked.
std::vector<std::size_t> progress_values(bool every_step) {
  EnsembleOptions options;
  options.runs = 50;
  options.steps = 5;
  options.seed = 1;
  options.threads = 3;
  options.progress_every_step = every_step;
  std::mutex mutex;
  std::vector<std::size_t> reported;
  options.on_progress = [&](std::size_t done) {
    std::lock_guard lock(mutex);
    reported.push_back(done);
  };
  run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), options);
  std::sort(reported.begin(), reported.end());
  return reported;
}

TEST(Ensemble, ReportsProgressPerRun) {
  std::vector<std::size_t> expected;
  for (std::size_t run = 1; run <= 50; ++run) expected.push_back(run * 5);
  EXPECT_EQ(progress_values(false), expected);
}

TEST(Ensemble, ReportsProgressPerStep) {
  std::vector<std::size_t> expected;
  for (std::size_t step = 1; step <= 250; ++step) expected.push_back(step);
  EXPECT_EQ(progress_values(true), expected);
}

// An AbstractPlant that throws at step `fail_step` of run `fail_run`.
class FailingPlant final : public ergopark::loop::Plant {
 public:
  FailingPlant(std::uint64_t fail_run, std::size_t fail_step) : inner_(paper().classes), fail_run_(fail_run), fail_step_(fail_step) {}
  void start_run(std::uint64_t run, ergopark::random::Rng& rng) override {
    run_ = run;
    inner_.start_run(run, rng);
  }
  void step(std::size_t k, std::span<const double> incentive, ergopark::random::Rng& rng,
            const ergopark::loop::PlantOutput& out) override {
    if (run_ == fail_run_ && k == fail_step_) throw std::runtime_error("plant failed in run " + std::to_string(run_));
    inner_.step(k, incentive, rng, out);
  }

 private:
  AbstractPlant inner_;
  std::uint64_t fail_run_, run_ = 0;
  std::size_t fail_step_;
};

TEST(Ensemble, PlantExceptionsPropagate) {
  for (std::size_t threads : {1U, 2U, 4U}) {
    SCOPED_TRACE(testing::Message() << threads << " threads");
    EnsembleOptions options;
    options.runs = 60;
    options.steps = 20;
    options.seed = 2;
    options.threads = threads;
    try {
      run_ensemble(paper().feedback_loop(), [] { return std::make_unique<FailingPlant>(37, 7); },
                   paper().signal_layout(), options);
      ADD_FAILURE() << "expected the plant's exception";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "plant failed in run 37");
    }
  }
}

TEST(Ensemble, FactoryExceptionsPropagate) {
  EnsembleOptions options;
  options.runs = 10;
  options.steps = 5;
  options.threads = 2;
  const PlantFactory broken = []() -> std::unique_ptr<ergopark::loop::Plant> { throw std::logic_error("no plant"); };
  EXPECT_THROW(run_ensemble(paper().feedback_loop(), broken, paper().signal_layout(), options), std::logic_error);
}

TEST(Ensemble, RejectsZeroThreads) {
  EnsembleOptions options;
  options.runs = 10;
  options.steps = 5;
  options.threads = 0;
  EXPECT_THROW(run_ensemble(paper().feedback_loop(), abstract_plants(), paper().signal_layout(), options),
               std::invalid_argument);
}

TEST(AbstractPlant, FirstStepUsesRandomInitialProbabilitiesThenTheLogit) {
  // At step 0 each class draws from Dirichlet(1, 1, 1) probabilities, so across runs a class's mean count at
  // each location is a third of the class (20/3 electric); from step 1 on, at pi = (0, 0), electric drivers
  // almost surely park in the City (p = 1 - 7e-20).
  AbstractPlant plant(paper().classes);
  EXPECT_EQ(plant.population().num_drivers(), 100U);
  const std::size_t runs = 4000;
  std::vector<double> mean_step0(6, 0.0);
  const std::vector<double> zero{0.0, 0.0};
  for (std::size_t run = 0; run < runs; ++run) {
    ergopark::random::Rng rng = ergopark::random::make_rng(13, run);
    plant.start_run(run, rng);
    std::vector<double> occupancy(3, 0.0), choices(6, 0.0);
    plant.step(0, zero, rng, ergopark::loop::PlantOutput{occupancy, choices, {}});
    ASSERT_EQ(occupancy[0], choices[0] + choices[3]);
    ASSERT_EQ(occupancy[0] + occupancy[1] + occupancy[2], 100.0);
    for (std::size_t i = 0; i < 6; ++i) mean_step0[i] += choices[i] / static_cast<double>(runs);
    std::fill(occupancy.begin(), occupancy.end(), 0.0);
    std::fill(choices.begin(), choices.end(), 0.0);
    plant.step(1, zero, rng, ergopark::loop::PlantOutput{occupancy, choices, {}});
    ASSERT_EQ(choices[2], 20.0);
  }
  // Electric count at a location: with p ~ Dirichlet(1,1,1), marginally Beta(1, 2) (mean 1/3, variance 1/18,
  // so E[p(1-p)] = 1/6), and Binomial(20, p) given p, the count's variance is 20/6 + 400/18 = 25.6; the mean
  // over 4000 runs has SE sqrt(25.6 / 4000) = 0.080. Within 5 SE.
  for (std::size_t l = 0; l < 3; ++l) EXPECT_NEAR(mean_step0[l], 20.0 / 3.0, 5.0 * 0.080) << l;
  // Combustion: 80/6 + 6400/18 = 368.9, SE 0.304.
  for (std::size_t l = 0; l < 3; ++l) EXPECT_NEAR(mean_step0[3 + l], 80.0 / 3.0, 5.0 * 0.304) << l;
}

TEST(AbstractPlant, AGivenInitialTableReplacesTheRandomProbabilitiesAtStepZeroOnly) {
  // Everyone in suburb2 at step 0 (the paper's classes: electric, combustion; locations suburb1, suburb2,
  // city), then the logit: at pi = (0, 0) electric drivers park in the City (p = 1 - 7e-20).
  const std::vector<double> all_in_suburb2{0, 1, 0, 0, 1, 0};
  AbstractPlant plant(paper().classes, all_in_suburb2);
  const std::vector<double> zero{0.0, 0.0};
  for (std::size_t run = 0; run < 3; ++run) {
    ergopark::random::Rng rng = ergopark::random::make_rng(17, run);
    plant.start_run(run, rng);
    std::vector<double> occupancy(3, 0.0), choices(6, 0.0);
    plant.step(0, zero, rng, ergopark::loop::PlantOutput{occupancy, choices, {}});
    EXPECT_EQ(occupancy, (std::vector<double>{0, 100, 0}));
    EXPECT_EQ(choices, (std::vector<double>{0, 20, 0, 0, 80, 0}));
    std::fill(occupancy.begin(), occupancy.end(), 0.0);
    std::fill(choices.begin(), choices.end(), 0.0);
    plant.step(1, zero, rng, ergopark::loop::PlantOutput{occupancy, choices, {}});
    EXPECT_EQ(choices[2], 20.0);
  }
}

TEST(AbstractPlant, RejectsAnInitialTableThatIsNotOneDistributionPerClass) {
  const auto make = [](std::vector<double> p) { return AbstractPlant(paper().classes, std::move(p)); };
  EXPECT_THROW(make({0, 0, 1}), std::invalid_argument);                  // one class's row only
  EXPECT_THROW(make({0, 0, 1, 0.5, 0.4, 0.0}), std::invalid_argument);   // a row summing to 0.9
  EXPECT_THROW(make({0, 0, 1, 1.5, -0.5, 0.0}), std::invalid_argument);  // a negative probability
  EXPECT_NO_THROW(make({0.2, 0.3, 0.5, 0.0, 0.0, 1.0}));
}

}  // namespace
