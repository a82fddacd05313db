// `ergopark tune`'s design, measured on the abstract plant, always under a model error: the plant's
// drivers are not those the tuner designed on (their utilities off by a stated amount), so feedforward
// alone misses every reference and only the feedback can close the gap. Cases: the paper's scenario (the
// City liked 1 util more by both classes, then a reference step), scenarios the tuner has never seen
// (generated here: N from 50 to 5000, 1-5 suburbs, other weights and references, every utility off by up
// to 1 util), and the 3-suburb scenario with a common-mode error (combustion drivers liking the
// City 1.5 utils more). Each must hold, over the stationary window (the second half of the run, or after
// the step):
//   - the mean error within tolerance of the steady error the design predicts (LoopAnalysis::steady_error
//     times the model error's occupancy shift d), and within 2 vehicles of 0 or 5 % of the largest |d_j|
//     (plus noise);
//   - the per-step error std within 1.3x the binomial floor, and the predicted spread within 10 % of it
//     (not after a reference step: the loop then runs at an operating point the design did not linearise);
//   - the mean error settled near its prediction (and the std within 1.5 floors) from about the predicted
//     settling step on.
// A broken loop fails them: `CrippledFeedbackFailsTheTargets` runs kappa x 0.01 through the same checks
// and requires them to fail (feedforward then leaves nearly all of d).
//
// Tolerances: the design aims at 1.2x the floor, so 1.3x leaves 8 % for the error of a std estimated
// from 200 runs x 100 steps (its relative standard error is ~1 / sqrt(2 x 200) = 3.5 % per step, less
// averaged over steps) and the linearisation's own error. The mean error is checked against its
// prediction within 0.5 vehicles + 25 % of the prediction (the linearisation at pi* of a logit whose
// operating point the error moved: measured 0.1-0.3 vehicles off) + 4.5 standard errors of the window
// mean (from the runs' own window means); against 0 within max(2, 5 % of the error) + the same noise term. 4.5 standard
// errors keep false alarms below 1e-5 per suburb and case. Seeds are fixed.
#include "abstract/abstract_plant.hpp"
#include "choice/response.hpp"
#include "design/operating_point.hpp"
#include "design/tuner.hpp"
#include "loop/ensemble.hpp"
#include "policy/lti.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace ergopark::design {
namespace {

struct Case {
  std::vector<choice::DriverClass> classes;  // the model the tuner designs on
  std::vector<double> reference;
  std::vector<choice::DriverClass> truth;    // the drivers the plant simulates: the model, wrong
  std::optional<loop::ReferencesFrom> change;  // a reference step
};

struct Measured {
  std::vector<double> mean_error, error_std, standard_error;  // over the stationary window
  std::size_t settled = 0;  // first step from which every suburb stays settled near its prediction
};

struct Tuned {
  Design design;
  std::vector<double> predicted;  // steady mean error of every suburb under the case's model error
  double model_error = 0.0;       // the largest occupancy shift |d_j| it makes (vehicles)
};

random::Rng unused_tastes() { return random::make_rng(0, 0); }

// Designs on the model, and predicts the steady error the plant's drivers leave: their occupancy shift
// d at pi* (on the logit, exact) through the design's steady-error matrix, with a reference step Delta
// entering as d - Delta.
Tuned tuned(const Case& c, const TuneGoals& goals = {}) {
  random::Rng tastes = unused_tastes();
  const choice::Population model(c.classes, tastes);
  const std::vector<std::optional<control::Limits>> no_limits(c.reference.size());
  const OperatingPoint op = operating_point(model, c.reference, no_limits);
  EXPECT_TRUE(op.unreachable.empty());
  std::vector<loop::SuburbControl> current;
  for (double r : c.reference) current.push_back({r, control::Controller::constant(0.0), control::delay(1)});
  Tuned t{tune(current, op.jacobian(), op.covariance(), op.incentive, goals), {}};
  const auto m = static_cast<Eigen::Index>(c.reference.size());
  tastes = unused_tastes();
  Eigen::VectorXd d = choice::response(choice::Population(c.truth, tastes), op.incentive).expected.head(m) -
                      op.response.expected.head(m);
  if (c.change)
    for (Eigen::Index j = 0; j < m; ++j) d(j) -= c.change->reference[static_cast<std::size_t>(j)] - c.reference[static_cast<std::size_t>(j)];
  t.model_error = d.cwiseAbs().maxCoeff();
  if (t.design.analysis.stable) {
    const Eigen::VectorXd e = t.design.analysis.steady_error * d;
    t.predicted.assign(e.begin(), e.end());
  }
  return t;
}

// The same design with every feedback gain scaled: kappa x 0.01 is feedforward in all but name.
Design scaled(Design d, double factor) {
  for (std::size_t j = 0; j < d.controls.size(); ++j) {
    d.suburbs[j].kappa *= factor;
    d.controls[j].controller = make_controller(d.suburbs[j], d.form, std::nullopt);
  }
  return d;
}

double noise(double standard_error) { return 4.5 * standard_error; }
double prediction_tolerance(double predicted, double standard_error) {
  return 0.5 + 0.25 * std::abs(predicted) + noise(standard_error);
}

Measured measure(const Case& c, const Design& d, const std::vector<double>& predicted, std::size_t runs,
                 std::size_t steps, std::uint64_t seed) {
  const std::size_t m = c.reference.size();
  std::vector<std::string> suburbs, classes;
  for (std::size_t j = 0; j < m; ++j) suburbs.push_back("s" + std::to_string(j));
  for (const auto& k : c.truth) classes.push_back(k.name);
  const loop::SignalLayout layout(suburbs, "city", classes, {});
  const std::size_t from = c.change ? c.change->step + (steps - c.change->step) / 2 : steps / 2;
  loop::EnsembleOptions o;
  o.runs = runs;
  o.steps = steps;
  o.seed = seed;
  o.threads = 2;
  o.window_from = from;
  std::vector<control::Controller> controllers;
  for (const auto& s : d.controls) controllers.push_back(s.controller);
  std::vector<loop::ReferencesFrom> changes;
  if (c.change) changes.push_back(*c.change);
  const loop::FeedbackLoop loop(d.controls, std::make_shared<policy::LtiPolicy>(controllers), changes);
  const loop::StepStatistics stats = loop::run_ensemble(
      loop, [&] { return std::make_unique<abstract::AbstractPlant>(c.truth); }, layout, o);
  Measured out{std::vector<double>(m, 0.0), std::vector<double>(m, 0.0), std::vector<double>(m, 0.0), 0};
  for (std::size_t j = 0; j < m; ++j) {
    // The window mean of each run (RunWindow's column for the signal), and the spread of those across runs.
    std::vector<double> per_run;
    for (std::size_t i = 0; i < stats.runs(); ++i) per_run.push_back(stats.run_means(i)[m + j]);
    double mean = 0.0, m2 = 0.0;
    for (double x : per_run) mean += x / static_cast<double>(per_run.size());
    for (double x : per_run) m2 += (x - mean) * (x - mean);
    out.mean_error[j] = mean;
    out.standard_error[j] = std::sqrt(m2 / static_cast<double>(per_run.size() - 1) / static_cast<double>(per_run.size()));
    for (std::size_t k = from; k < steps; ++k) out.error_std[j] += stats.stddev(k, m + j) / static_cast<double>(steps - from);
  }
  const std::size_t first = c.change ? c.change->step : 0;
  for (std::size_t k = steps; k-- > first + 1;) {
    bool settled = true;
    for (std::size_t j = 0; j < m; ++j)
      settled = settled &&
                std::abs(stats.mean(k, m + j) - predicted[j]) <=
                    prediction_tolerance(predicted[j], d.analysis.floor[j] / std::sqrt(static_cast<double>(runs))) &&
                stats.stddev(k, m + j) <= 1.5 * d.analysis.floor[j];
    if (!settled) {
      out.settled = k + 1 - first;
      break;
    }
  }
  return out;
}

// Every target the case misses, one line each (empty: all met).
std::vector<std::string> missed_targets(const Case& c, const Tuned& t, const Measured& got, std::size_t settle_within) {
  std::vector<std::string> missed;
  const auto miss = [&](bool ok, std::size_t j, const std::string& what, double value, double limit) {
    if (!ok) missed.push_back("suburb " + std::to_string(j) + ": " + what + " " + std::to_string(value) + " beyond " +
                              std::to_string(limit));
  };
  const Design& d = t.design;
  for (std::size_t j = 0; j < c.reference.size(); ++j) {
    const double se = got.standard_error[j];
    if (!c.change) {  // after a step the loop runs at another operating point than the one it was designed at
      miss(got.error_std[j] <= 1.3 * d.analysis.floor[j], j, "error std", got.error_std[j], 1.3 * d.analysis.floor[j]);
      miss(std::abs(d.analysis.error_std[j] - got.error_std[j]) <= 0.10 * got.error_std[j], j, "predicted std",
           d.analysis.error_std[j], got.error_std[j]);
    }
    miss(std::abs(got.mean_error[j] - t.predicted[j]) <= prediction_tolerance(t.predicted[j], se), j,
         "mean error off its prediction " + std::to_string(t.predicted[j]) + " by", std::abs(got.mean_error[j] - t.predicted[j]),
         prediction_tolerance(t.predicted[j], se));
    const double allowed = std::max(2.0, 0.05 * t.model_error) + noise(se);
    miss(std::abs(got.mean_error[j]) <= allowed, j, "mean error", got.mean_error[j], allowed);
  }
  if (got.settled > settle_within)
    missed.push_back("settled at step " + std::to_string(got.settled) + ", after " + std::to_string(settle_within));
  return missed;
}

// About the predicted settling: the linearised loop's 2 % time, with room for the tolerance band's width
// and the nonlinearity of the first steps.
std::size_t settle_limit(const Design& d) { return 2 * *d.analysis.settling_steps + 10; }

void expect_targets(const Case& c, const Tuned& t, const Measured& got, const std::string& what) {
  for (const auto& line : missed_targets(c, t, got, settle_limit(t.design))) ADD_FAILURE() << what << ": " << line;
}

// The drivers with every class's utility of `location` moved by `by` utils.
std::vector<choice::DriverClass> liking(std::vector<choice::DriverClass> classes, std::size_t location, double by,
                                        std::optional<std::size_t> only_class = std::nullopt) {
  for (std::size_t i = 0; i < classes.size(); ++i)
    if (!only_class || *only_class == i) classes[i].attribute_utility[location] += by;
  return classes;
}

Case paper_with_city_error() {
  const auto classes = test_support::paper_classes();
  return Case{classes, {25.0, 35.0}, liking(classes, 2, 1.0), std::nullopt};
}

TEST(Tuner, PaperScenarioMeetsItsTargets) {
  const Case paper = paper_with_city_error();
  const Tuned t = tuned(paper);
  const Design& d = t.design;
  EXPECT_TRUE(d.analysis.stable);
  EXPECT_LE(d.analysis.spread_ratio(), 1.2);
  EXPECT_LE(d.analysis.steady_error_bound(), 0.02 * (1 + 1e-6));
  // Theorem 1's precondition kept, on the controllers built: every pole strictly inside the unit circle.
  ASSERT_EQ(d.controls.size(), 2U);
  for (const auto& control : d.controls) EXPECT_TRUE(control.controller.system().is_stable());
  expect_targets(paper, t, measure(paper, d, t.predicted, 400, 300, 11), "paper, the City liked 1 more");
}

TEST(Tuner, FollowsAReferenceStepUnderModelError) {
  Case paper = paper_with_city_error();
  paper.change = loop::ReferencesFrom{150, {28.0, 32.0}, loop::kNoReference};
  const Tuned t = tuned(paper);
  expect_targets(paper, t, measure(paper, t.design, t.predicted, 400, 400, 12), "paper, reference step at 150");
}

// The scenario: 600 drivers, three suburbs, and combustion drivers liking the City 1.5 utils more
// than the model says. Feedforward alone leaves about 56 / 71 / 26 vehicles short; a design that set beta
// to 0.98 and each gain from J_jj alone left 5.7 / 6.8 / 3.2 (the common mode's loop gain is ~1/7 of the
// others'). Target: mean error within 2 vehicles on every suburb, spread within 1.5x the floor.
Case three_suburbs() {
  std::vector<choice::DriverClass> classes{
      choice::DriverClass{"electric", 120, {1.5, 1.5, 1.5}, {-4.0, -4.5, -5.0, -3.0}, 0.0, {}, {}, {}},
      choice::DriverClass{"combustion", 480, {1.0, 1.0, 1.0}, {-5.0, -5.5, -6.5, -3.0}, 0.0, {}, {}, {}},
  };
  return Case{classes, {120.0, 160.0, 60.0}, liking(classes, 3, 1.5, 1), std::nullopt};
}

TEST(Tuner, RejectsACommonModeModelError) {
  const Case c = three_suburbs();
  const Tuned t = tuned(c);
  const Measured got = measure(c, t.design, t.predicted, 200, 600, 13);
  expect_targets(c, t, got, "three suburbs, combustion liking the City 1.5 more");
  for (std::size_t j = 0; j < 3; ++j) {
    EXPECT_LE(std::abs(got.mean_error[j]), 2.0) << "suburb " << j;
    EXPECT_LE(got.error_std[j], 1.5 * t.design.analysis.floor[j]) << "suburb " << j;
  }
}

TEST(Tuner, SettlingGoalTradesSpreadForSpeed) {
  const Case paper = paper_with_city_error();
  const Design fast = tuned(paper, TuneGoals{1.4, 6}).design;
  const Design calm = tuned(paper, TuneGoals{1.05, std::nullopt}).design;
  EXPECT_LE(*fast.analysis.settling_steps, 6U);
  EXPECT_TRUE(fast.notes.empty());
  EXPECT_LE(calm.analysis.spread_ratio(), 1.05);
  EXPECT_GT(fast.loop_gain, calm.loop_gain);
  EXPECT_GT(*calm.analysis.settling_steps, *fast.analysis.settling_steps);
  // A settling time the spread does not allow is said, not silently missed; so is an impossible spread.
  EXPECT_FALSE(tuned(paper, TuneGoals{1.05, 2}).design.notes.empty());
  EXPECT_THROW(tuned(paper, TuneGoals{1.0, std::nullopt}), std::invalid_argument);
  EXPECT_THROW(tuned(paper, TuneGoals{1.2, std::nullopt, ControllerForm::lag, 0.0}), std::invalid_argument);
}

// The steady error the design promises, on a loop small enough to solve by hand: one suburb, a lag
// controller behind a one-step delay leaves (1 - beta) / (1 - beta + g) of a model error; the goal picks
// beta for it, and the integrator leaves none.
TEST(Tuner, ChoosesBetaForTheSteadyErrorGoal) {
  const std::vector<loop::SuburbControl> one{{10.0, control::Controller::constant(0.0), control::delay(1)}};
  const Eigen::MatrixXd j = Eigen::MatrixXd::Constant(1, 1, 20.0), sigma = Eigen::MatrixXd::Constant(1, 1, 4.0);
  const std::vector<double> ff{1.0};
  for (double goal : {0.005, 0.02, 0.1}) {
    const Design d = tune(one, j, sigma, ff, TuneGoals{1.2, std::nullopt, ControllerForm::lag, goal});
    const double leak = 1.0 - d.suburbs[0].beta, g = d.loop_gain;
    EXPECT_NEAR(leak / (leak + g), goal, 1e-6 * goal) << goal;
    EXPECT_NEAR(-d.analysis.steady_error(0, 0), goal, 1e-6 * goal) << goal;
  }
  const Design pi = tune(one, j, sigma, ff, TuneGoals{1.2, std::nullopt, ControllerForm::pi, 0.02});
  EXPECT_NEAR(pi.analysis.steady_error(0, 0), 0.0, 1e-12);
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
  // The model error: every class's utility of every location off by up to 1 util.
  c.truth = c.classes;
  for (auto& dc : c.truth)
    for (double& u : dc.attribute_utility) u += uniform(-1.0, 1.0);
  return c;
}

TEST(Tuner, MeetsTheTargetsOnScenariosItHasNeverSeen) {
  for (std::uint64_t i = 0; i < 10; ++i) {
    const Case c = generated(i);
    std::size_t n = 0;
    for (const auto& dc : c.classes) n += dc.count;
    const std::string what = "generated scenario " + std::to_string(i) + " (" + std::to_string(n) + " drivers, " +
                             std::to_string(c.reference.size()) + " suburbs)";
    const Tuned t = tuned(c);
    ASSERT_TRUE(t.design.analysis.stable) << what;
    expect_targets(c, t, measure(c, t.design, t.predicted, 200, 200, 100 + i), what);
  }
}

// The checks above tell a working loop from a broken one: with every gain x 0.01 (feedforward in all
// but name) each case misses its targets, and so does the earlier design (beta 0.98) on the common mode.
TEST(Tuner, CrippledFeedbackFailsTheTargets) {
  std::vector<Case> cases{paper_with_city_error(), three_suburbs()};
  for (std::uint64_t i : {std::uint64_t{0}, std::uint64_t{3}}) cases.push_back(generated(i));
  for (const Case& c : cases)
    for (double factor : {0.0, 0.01, 0.3}) {
      Tuned t = tuned(c);
      const std::size_t limit = settle_limit(t.design);
      t.design = scaled(t.design, factor);
      const auto missed = missed_targets(c, t, measure(c, t.design, t.predicted, 200, 300, 14), limit);
      EXPECT_FALSE(missed.empty()) << "kappa x " << factor;
    }
  const Case c = three_suburbs();
  Tuned t = tuned(c);
  for (auto& s : t.design.suburbs) s.beta = 0.98;
  for (std::size_t j = 0; j < 3; ++j) t.design.controls[j].controller = make_controller(t.design.suburbs[j], t.design.form, std::nullopt);
  const Measured got = measure(c, t.design, t.predicted, 200, 600, 13);
  EXPECT_GT(*std::max_element(got.mean_error.begin(), got.mean_error.end()), 4.0);
}

}  // namespace
}  // namespace ergopark::design
