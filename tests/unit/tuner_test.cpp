// `ergopark tune`'s design, measured on the abstract plant: the paper's scenario and scenarios the
// tuner has never seen (generated here: N from 50 to 5000, 1-5 suburbs, other weights and references).
// Targets (issue 9): stationary per-step error std <= 1.3x the binomial floor and |mean error| <= 2
// vehicles on every suburb; the mean error settled (|mean| <= 2, std <= 1.5x floor from then on) within
// 100 steps of the paper's random initial conditions (within 20 for the paper); the predicted spread
// within 10 % of the measured one.
//
// Tolerances: the design aims at 1.2x the floor, so 1.3x leaves 8 % for the error of a std estimated
// from 200 runs x 100 steps (its relative standard error is ~1 / sqrt(2 x 200) = 3.5 % per step, less
// averaged over steps) and the linearisation's own error. "Mean error within 2 vehicles" is checked as
// within 2 + 4.5 standard errors (floor / sqrt(runs)) of 0: with thousands of drivers the floor is
// ~20 vehicles, and a mean across 200 runs then wanders by more than 2 from noise alone; 4.5 standard
// errors keep false alarms below 1e-5 per step and suburb. Seeds are fixed.
#include "abstract/abstract_plant.hpp"
#include "design/operating_point.hpp"
#include "design/tuner.hpp"
#include "loop/ensemble.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace ergopark::design {
namespace {

struct Case {
  std::vector<choice::DriverClass> classes;
  std::vector<double> reference;
};

struct Measured {
  std::vector<double> mean_error, error_std;  // over steps K/2..K-1
  std::size_t settled = 0;                    // first step from which every suburb stays settled
};

Design tuned(const Case& c, const TuneGoals& goals = {}) {
  random::Rng unused = random::make_rng(0, 0);
  const choice::Population population(c.classes, unused);
  const std::vector<std::optional<control::Limits>> no_limits(c.reference.size());
  const OperatingPoint op = operating_point(population, c.reference, no_limits);
  EXPECT_TRUE(op.unreachable.empty());
  std::vector<loop::SuburbControl> current;
  for (double r : c.reference) current.push_back({r, control::Controller::constant(0.0), control::delay(1)});
  return tune(current, op.jacobian(), op.covariance(), op.incentive, goals);
}

double mean_tolerance(double floor, std::size_t runs) { return 2.0 + 4.5 * floor / std::sqrt(static_cast<double>(runs)); }

Measured measure(const Case& c, const Design& d, std::size_t runs, std::size_t steps, std::uint64_t seed) {
  const std::size_t m = c.reference.size();
  std::vector<std::string> suburbs, classes;
  for (std::size_t j = 0; j < m; ++j) suburbs.push_back("s" + std::to_string(j));
  for (const auto& k : c.classes) classes.push_back(k.name);
  const loop::SignalLayout layout(suburbs, "city", classes, {});
  loop::EnsembleOptions o;
  o.runs = runs;
  o.steps = steps;
  o.seed = seed;
  o.threads = 2;
  const loop::StepStatistics stats = loop::run_ensemble(
      loop::FeedbackLoop(d.controls), [&] { return std::make_unique<abstract::AbstractPlant>(c.classes); }, layout, o);
  Measured out{std::vector<double>(m, 0.0), std::vector<double>(m, 0.0), 0};
  for (std::size_t k = steps / 2; k < steps; ++k)
    for (std::size_t j = 0; j < m; ++j) {
      out.mean_error[j] += stats.mean(k, m + j) / static_cast<double>(steps - steps / 2);
      out.error_std[j] += stats.stddev(k, m + j) / static_cast<double>(steps - steps / 2);
    }
  for (std::size_t k = steps; k-- > 1;) {
    bool settled = true;
    for (std::size_t j = 0; j < m; ++j)
      settled = settled && std::abs(stats.mean(k, m + j)) <= mean_tolerance(d.analysis.floor[j], runs) &&
                stats.stddev(k, m + j) <= 1.5 * d.analysis.floor[j];
    if (!settled) {
      out.settled = k + 1;
      break;
    }
  }
  return out;
}

void expect_targets(const Case& c, const Design& d, const Measured& got, std::size_t runs, std::size_t settle_within,
                    const std::string& what) {
  for (std::size_t j = 0; j < c.reference.size(); ++j) {
    SCOPED_TRACE(what + ", suburb " + std::to_string(j));
    EXPECT_LE(got.error_std[j], 1.3 * d.analysis.floor[j]);
    EXPECT_LE(std::abs(got.mean_error[j]), mean_tolerance(d.analysis.floor[j], runs));
    EXPECT_NEAR(d.analysis.error_std[j], got.error_std[j], 0.10 * got.error_std[j]);
  }
  EXPECT_LE(got.settled, settle_within) << what;
}

TEST(Tuner, PaperScenarioMeetsItsTargets) {
  const Case paper{test_support::paper_classes(), {25.0, 35.0}};
  const Design d = tuned(paper);
  EXPECT_TRUE(d.analysis.stable);
  EXPECT_LE(d.analysis.spread_ratio(), 1.2);
  // Theorem 1's precondition kept, on the controllers built: every pole strictly inside the unit circle.
  ASSERT_EQ(d.controls.size(), 2U);
  for (const auto& control : d.controls) EXPECT_TRUE(control.controller.system().is_stable());
  expect_targets(paper, d, measure(paper, d, 400, 300, 11), 400, 20, "paper");
}

TEST(Tuner, SettlingGoalTradesSpreadForSpeed) {
  const Case paper{test_support::paper_classes(), {25.0, 35.0}};
  const Design fast = tuned(paper, TuneGoals{1.4, 6});
  const Design calm = tuned(paper, TuneGoals{1.05, std::nullopt});
  EXPECT_LE(*fast.analysis.settling_steps, 6U);
  EXPECT_TRUE(fast.notes.empty());
  EXPECT_LE(calm.analysis.spread_ratio(), 1.05);
  EXPECT_GT(fast.loop_gain, calm.loop_gain);
  EXPECT_GT(*calm.analysis.settling_steps, *fast.analysis.settling_steps);
  // A settling time the spread does not allow is said, not silently missed; so is an impossible spread.
  EXPECT_FALSE(tuned(paper, TuneGoals{1.05, 2}).notes.empty());
  EXPECT_THROW(tuned(paper, TuneGoals{1.0, std::nullopt}), std::invalid_argument);
}

// Scenarios the tuner has never seen: drivers, classes, suburbs, weights and references drawn at random.
Case generated(std::uint64_t index) {
  random::Rng rng = random::make_rng(2026, index);
  const auto uniform = [&](double a, double b) { return a + (b - a) * random::uniform01(rng); };
  const std::size_t m = 1 + index % 5;
  const double n = std::exp(uniform(std::log(50.0), std::log(5000.0)));
  Case c;
  const std::size_t classes = 1 + rng() % 3;
  double remaining = n;
  for (std::size_t k = 0; k < classes; ++k) {
    choice::DriverClass dc;
    dc.name = "class" + std::to_string(k);
    dc.count = k + 1 == classes ? static_cast<std::size_t>(remaining) : static_cast<std::size_t>(remaining * uniform(0.2, 0.7));
    dc.count = std::max<std::size_t>(dc.count, 10);
    remaining -= static_cast<double>(dc.count);
    for (std::size_t j = 0; j < m; ++j) dc.incentive_weight.push_back(uniform(0.5, 20.0));
    for (std::size_t l = 0; l <= m; ++l) dc.attribute_utility.push_back(uniform(-70.0, -30.0));
    dc.city_bias = uniform(0.0, 40.0);
    c.classes.push_back(dc);
  }
  std::size_t total = 0;
  for (const auto& dc : c.classes) total += dc.count;
  // References: shares of N, every location (the City included) at least 8 % of the drivers.
  std::vector<double> share(m + 1);
  double sum = 0.0;
  for (double& s : share) sum += s = uniform(1.0, 3.0);
  for (std::size_t j = 0; j < m; ++j) c.reference.push_back(std::round(static_cast<double>(total) * share[j] / sum));
  return c;
}

TEST(Tuner, MeetsTheTargetsOnScenariosItHasNeverSeen) {
  for (std::uint64_t i = 0; i < 10; ++i) {
    const Case c = generated(i);
    std::size_t n = 0;
    for (const auto& dc : c.classes) n += dc.count;
    const std::string what = "generated scenario " + std::to_string(i) + " (" + std::to_string(n) + " drivers, " +
                             std::to_string(c.reference.size()) + " suburbs)";
    const Design d = tuned(c);
    ASSERT_TRUE(d.analysis.stable) << what;
    expect_targets(c, d, measure(c, d, 200, 200, 100 + i), 200, 100, what);
  }
}

}  // namespace
}  // namespace ergopark::design
