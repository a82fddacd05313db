// Policies (src/policy) and the scenario's `policies:` and `events:` (scenario/scenario.hpp).
#include "abstract/abstract_plant.hpp"
#include "design/operating_point.hpp"
#include "loop/ensemble.hpp"
#include "policy/band.hpp"
#include "policy/fixed.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "support/scenario_text.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ergopark {
namespace {

using scenario::InputError;
using scenario::parse_scenario;

using test_support::problems;
using test_support::text_of;

// One step of a policy with the given filtered measurements against references 100 and 50.
std::vector<double> act(const policy::Policy& p, std::vector<double>& x, std::vector<double> filtered) {
  const std::vector<double> reference{100.0, 50.0};
  std::vector<double> error(2), offer(3), next(x.size());
  for (std::size_t j = 0; j < 2; ++j) error[j] = reference[j] - filtered[j];
  p.act(0, policy::Inputs{reference, filtered, error, ergopark::loop::kNoReference, 0.0}, x, next, offer);
  x = next;
  return {offer[0], offer[1]};
}

TEST(BandPolicy, StepsOutsideTheBandAtMostEveryPStepsWithinLimits) {
  const policy::BandPolicy band(policy::BandRule{0.1, 0.5, 2, {0.0, 1.2}, {1.0, 0.2}});
  EXPECT_FALSE(band.linear_time_invariant());
  std::vector<double> x(band.nstates());
  band.initial_state(x);
  // Suburb 0 under-used (85 < 90): up by 0.5; suburb 1 over-used (60 > 55): down, but not below 0.
  EXPECT_EQ(act(band, x, {85.0, 60.0}), (std::vector<double>{1.2, 0.0}));  // 1.5 capped at 1.2
  // Inside the band nothing changes; outside it, not again before `every` = 2 steps have passed.
  EXPECT_EQ(act(band, x, {20.0, 50.0}), (std::vector<double>{1.2, 0.0}));
  EXPECT_EQ(act(band, x, {200.0, 40.0}), (std::vector<double>{0.7, 0.5}));
  EXPECT_EQ(act(band, x, {95.0, 52.0}), (std::vector<double>{0.7, 0.5}));
  EXPECT_THROW(policy::BandPolicy(policy::BandRule{0.1, 0.0, 1, {0.0, 1.0}, {0.0}}), std::invalid_argument);
  EXPECT_THROW(policy::BandPolicy(policy::BandRule{0.1, 0.1, 0, {0.0, 1.0}, {0.0}}), std::invalid_argument);
}

const std::string kPolicies = R"(policies:
  - {name: guess, type: fixed, incentive: {suburb1: 5, suburb2: 6}}
  - {name: model, type: fixed, incentive: auto}
  - {name: sfpark, type: band, band: 0.2, step: 0.25, every: 2, limits: {min: 0, max: 8}}
)";

TEST(Policies, ScenarioListsBuiltInAndNamedPolicies) {
  const scenario::Scenario s = parse_scenario(text_of("scenarios/paper.yaml") + kPolicies, "test.yaml");
  EXPECT_EQ(s.policy_names(), (std::vector<std::string>{"controlled", "none", "guess", "model", "sfpark"}));
  const auto& model = dynamic_cast<const policy::FixedPolicy&>(*s.policies[3].policy);
  // auto is pi*, where the logit's expected occupancies meet the references.
  const design::OperatingPoint op = design::operating_point(s.population(), s.references(), s.incentive_limits());
  EXPECT_EQ(model.incentive(), op.incentive);
  EXPECT_EQ(dynamic_cast<const policy::FixedPolicy&>(*s.policies[2].policy).incentive(), (std::vector<double>{5, 6}));
  EXPECT_FALSE(s.policies[4].policy->linear_time_invariant());
  EXPECT_THROW(s.feedback_loop("nonesuch"), InputError);
}


TEST(Policies, BadEntriesAreReportedWithTheirKeys) {
  const std::string paper = text_of("scenarios/paper.yaml");
  EXPECT_NE(problems(paper + "policies:\n  - {name: x, type: magic}\n").find("policies[0].type: expected one of fixed, band"),
            std::string::npos);
  EXPECT_NE(problems(paper + "policies:\n  - {name: none, type: fixed, incentive: 1}\n").find("policies[0].name"),
            std::string::npos);
  EXPECT_NE(problems(paper + "policies:\n  - {name: b, type: band, step: -1}\n").find("policies[0].step: expected a step > 0"),
            std::string::npos);
  EXPECT_NE(problems(paper + "policies:\n  - {name: f, type: fixed, incentive: {suburb1: 1}}\n")
                .find("policies[0].incentive.suburb2: missing"),
            std::string::npos);
  const std::string small = text_of("scenarios/small.yaml");
  const std::string moved = small.substr(0, small.find("  sumo_options")) + "  fixed_incentive: {suburb1: 5, suburb2: 6}\n" +
                            small.substr(small.find("  sumo_options"));
  EXPECT_NE(problems(moved).find("plant.fixed_incentive: a fixed incentive is a policy now"), std::string::npos) << problems(moved);
}

const std::string kFareRise = R"(events:
  - step: 5
    classes: {combustion: {utility: {suburb1: -52.944, suburb2: -62.444}}}
  - step: 8
    suburbs: {suburb1: {reference: 30}}
)";

TEST(Events, ClassesAndReferencesChangeFromTheirStepOn) {
  // The tuned twin: the paper's herding loop sits at all-or-nothing, where a fare rise changes nothing.
  const scenario::Scenario s = parse_scenario(text_of("scenarios/paper-tuned.yaml") + kFareRise, "test.yaml");
  EXPECT_EQ(s.events.steps, (std::vector<std::size_t>{5, 8}));
  ASSERT_EQ(s.events.classes.size(), 1U);
  EXPECT_EQ(s.events.classes[0].step, 5U);
  EXPECT_EQ(s.events.classes[0].classes[1].attribute_utility, (std::vector<double>{-52.944, -62.444, -35.0}));
  EXPECT_EQ(s.events.classes[0].classes[0].attribute_utility, s.classes[0].attribute_utility);  // untouched
  const loop::FeedbackLoop loop = s.feedback_loop();
  EXPECT_EQ(loop.references_at(7), (std::vector<double>{25.0, 35.0}));
  EXPECT_EQ(loop.references_at(8), (std::vector<double>{30.0, 35.0}));

  // Common random numbers: before the first event a run is the run without events, step for step.
  const scenario::Scenario plain = parse_scenario(text_of("scenarios/paper-tuned.yaml"), "test.yaml");
  const auto rows = [](const scenario::Scenario& sc) {
    abstract::AbstractPlant plant(sc.classes, std::nullopt, sc.events.classes);
    random::Rng rng = random::make_rng(1, 0);
    std::vector<std::vector<double>> out;
    sc.feedback_loop().simulate(0, 12, plant, rng, sc.signal_layout(),
                                [&](std::size_t, std::span<const double> row) { out.emplace_back(row.begin(), row.end()); });
    return out;
  };
  const auto with = rows(s), without = rows(plain);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(with[k], without[k]) << "step " << k;
  EXPECT_NE(with[5], without[5]);
  // From step 8 the error is against the new reference: e = 30 - yhat.
  EXPECT_DOUBLE_EQ(with[8][2], 30.0 - with[7][4]);
}

TEST(Events, BadEventsAreReported) {
  const std::string paper = text_of("scenarios/paper.yaml");
  EXPECT_NE(problems(paper + "events:\n  - {step: 0, suburbs: {suburb1: {reference: 3}}}\n").find("events[0].step"),
            std::string::npos);
  EXPECT_NE(problems(paper + "events:\n  - {step: 4, suburbs: {suburb1: {reference: 3}}}\n  - {step: 4, suburbs: {}}\n")
                .find("events[1].step: expected a step after 4"),
            std::string::npos);
  EXPECT_NE(problems(paper + "events:\n  - {step: 4, classes: {combustion: {count: 0}}}\n").find("count"), std::string::npos);
  EXPECT_NE(problems(paper + "events:\n  - {step: 4, classes: {combustion: {colour: red}}}\n").find("colour: unknown key"),
            std::string::npos);
}

// Issue 10's target: paper.yaml tuned, a bus-fare rise of 1 for combustion cars at both suburbs from
// step 300. Feedback returns to its references: RMS error over steps 350-999 within 1.5x the binomial
// floor (at the new operating point) on every suburb; a fixed incentive at the old pi* stays more than
// 3x the floor off on at least one. 1000 runs; the RMS error of a loop at 1.2x the floor estimates
// within ~1 %, so 1.5x and 3x are margins, not noise.
TEST(Events, AfterAFareRiseFeedbackReturnsAndAFixedIncentiveDoesNot) {
  std::string text = text_of("scenarios/paper-tuned.yaml") +
                     "policies:\n  - {name: fixed, type: fixed, incentive: auto}\n"
                     "events:\n  - step: 300\n    classes: {combustion: {utility: {suburb1: -52.944, suburb2: -62.444}}}\n";
  const scenario::Scenario s = parse_scenario(text, "test.yaml");
  scenario::Scenario after = s;
  after.classes = s.events.classes[0].classes;
  const std::vector<double> floor =
      design::operating_point(after.population(), after.references(), after.incentive_limits()).binomial_floor();
  loop::EnsembleOptions o;
  o.runs = 1000;
  o.steps = 1000;
  o.seed = 1;
  o.threads = 2;
  const auto rms = [&](const std::string& policy) {
    const loop::StepStatistics stats = loop::run_ensemble(
        s.feedback_loop(policy), [&] { return std::make_unique<abstract::AbstractPlant>(s.classes, std::nullopt, s.events.classes); },
        s.signal_layout(), o);
    std::vector<double> out;
    for (std::size_t j = 0; j < 2; ++j) {
      double squares = 0.0;
      for (std::size_t k = 350; k < 1000; ++k) {
        const double bias = stats.mean(k, 4 + j) - s.references()[j];
        squares += bias * bias + stats.stddev(k, 4 + j) * stats.stddev(k, 4 + j) * 999.0 / 1000.0;
      }
      out.push_back(std::sqrt(squares / 650.0));
    }
    return out;
  };
  const std::vector<double> tuned = rms("controlled"), fixed = rms("fixed");
  for (std::size_t j = 0; j < 2; ++j) EXPECT_LE(tuned[j], 1.5 * floor[j]) << "suburb " << j;
  EXPECT_TRUE(fixed[0] > 3.0 * floor[0] || fixed[1] > 3.0 * floor[1]) << fixed[0] << " " << fixed[1];
}

// Within a day (control every 300 s from t = 0 here) events are timed, and a suburb's reference may be
// a profile r(t): both become changes at the control periods they start in.
TEST(Events, WithinADayEventsAreTimedAndReferencesFollowAProfile) {
  std::string text = text_of("scenarios/small-within-day.yaml");
  const std::string first = "    reference: 75\n";
  text.replace(text.find(first), first.size(), "    reference: [[0, 40], [1500, 75], [2400, 90]]\n");
  text += "events:\n  - time_s: 1000\n    classes: {combustion: {utility: {suburb1: -52.944}}}\n"
          "  - time_s: 1800\n    suburbs: {suburb2: {reference: 80}}\n";
  const scenario::Scenario s = parse_scenario(text, test_support::source_path("scenarios/x.yaml").string());
  EXPECT_EQ(s.events.steps, (std::vector<std::size_t>{4, 5, 6, 8}));  // 1000 s -> period 4, 1500 -> 5, ...
  ASSERT_EQ(s.events.classes.size(), 1U);
  EXPECT_EQ(s.events.classes[0].step, 4U);
  const loop::FeedbackLoop loop = s.feedback_loop();
  EXPECT_EQ(loop.references_at(0), (std::vector<double>{40.0, 105.0}));
  EXPECT_EQ(loop.references_at(5), (std::vector<double>{75.0, 105.0}));
  EXPECT_EQ(loop.references_at(6), (std::vector<double>{75.0, 80.0}));
  EXPECT_EQ(loop.references_at(8), (std::vector<double>{90.0, 80.0}));

  const std::string path = test_support::source_path("scenarios/x.yaml").string();
  const auto problem = [&](const std::string& t) {
    try {
      parse_scenario(t, path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string plain = text_of("scenarios/small-within-day.yaml");
  EXPECT_NE(problem(plain + "events:\n  - {time_s: 600, capacity: {city: 0.5}}\n").find("SUMO cannot change"), std::string::npos);
  EXPECT_NE(problem(plain + "events:\n  - {step: 3, suburbs: {suburb1: {reference: 5}}}\n").find("time_s"), std::string::npos);
  EXPECT_NE(problem(plain + "events:\n  - {time_s: 90000, suburbs: {suburb1: {reference: 5}}}\n").find("before day_end_s"),
            std::string::npos);
  std::string abstract = text_of("scenarios/paper.yaml");
  abstract.replace(abstract.find("reference: 25"), 13, "reference: [[0, 20], [600, 25]]");
  EXPECT_NE(problem(abstract).find("needs a within_day SUMO plant"), std::string::npos);
}

}  // namespace
}  // namespace ergopark
