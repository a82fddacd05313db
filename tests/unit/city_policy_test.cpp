// Policies that regulate the City (src/policy/city.hpp): the City's fee as an actuator, incentives
// split across suburbs, and the scenario keys that set the City's reference.
#include "abstract/abstract_plant.hpp"
#include "choice/response.hpp"
#include "loop/ensemble.hpp"
#include "policy/city.hpp"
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

using test_support::problems;
using test_support::text_of;

// paper-tuned.yaml with the City's reference set: 30 of the 100 drivers (with no incentives all 100 park there).
std::string with_city_target(const std::string& policies) {
  std::string text = text_of("scenarios/paper-tuned.yaml");
  const std::string key = "city: city\n";
  text.replace(text.find(key), key.size(), "city: {name: city, reference: 30}\n");
  return text + "policies:\n" + policies;
}

std::vector<double> act(const policy::Policy& p, std::vector<double>& x, double city) {
  const std::vector<double> reference{25.0, 35.0}, filtered{25.0, 35.0}, error{0.0, 0.0};
  std::vector<double> offer(3, 0.0), next(x.size());
  p.act(0, policy::Inputs{reference, filtered, error, 40.0, city}, x, next, offer);
  x = next;
  return offer;
}

TEST(CityPolicy, BandRuleOnTheFeeIsSFparksPriceRule) {
  policy::BandRule rule;
  rule.band = 0.1;
  rule.step = 0.25;
  rule.every = 2;
  rule.limits = {0.0, 0.5};
  rule.initial = {0.0};
  const policy::CityPolicy price(rule, {}, 2);
  EXPECT_TRUE(price.prices_city());
  EXPECT_TRUE(price.regulates_city());
  EXPECT_FALSE(price.linear_time_invariant());
  std::vector<double> x(price.nstates());
  price.initial_state(x);
  // Above 40 x 1.1 the City is over-used: the fee rises, only on the City, at most every 2 steps, capped.
  EXPECT_EQ(act(price, x, 50.0), (std::vector<double>{0.0, 0.0, 0.25}));
  EXPECT_EQ(act(price, x, 50.0), (std::vector<double>{0.0, 0.0, 0.25}));
  EXPECT_EQ(act(price, x, 50.0), (std::vector<double>{0.0, 0.0, 0.5}));
  EXPECT_EQ(act(price, x, 41.0), (std::vector<double>{0.0, 0.0, 0.5}));  // inside the band
  EXPECT_EQ(act(price, x, 20.0), (std::vector<double>{0.0, 0.0, 0.25}));  // below: it falls
}

TEST(CityPolicy, SplitSpreadsOneIncentiveOverTheSuburbs) {
  const policy::CityPolicy relief(control::Controller(control::lag_controller(0.0, 0.5, 0.1)), {0.25, 0.75}, 2);
  EXPECT_FALSE(relief.prices_city());
  EXPECT_TRUE(relief.linear_time_invariant());
  std::vector<double> x(relief.nstates(), 0.0);
  const std::vector<double> offer = act(relief, x, 50.0);  // excess 10: u = 0.1 x 10 = 1
  EXPECT_DOUBLE_EQ(offer[0], 0.25);
  EXPECT_DOUBLE_EQ(offer[1], 0.75);
  EXPECT_EQ(offer[2], 0.0);
  EXPECT_THROW(policy::CityPolicy(control::Controller::constant(0.0), {0.5, 0.6}, 2), std::invalid_argument);
}

TEST(CityPolicy, TheFeeMovesDriversOutOfTheCity) {
  // The fee's utility weight defaults to minus the incentive weight: a fee of 1 at the City is worth
  // what an incentive of 1 at every suburb is (the logit depends on utility differences only).
  const scenario::Scenario s = scenario::parse_scenario(with_city_target("  - {name: p, type: cbd_price, controller: auto}\n"), "t.yaml");
  const choice::Population population = s.population();
  const choice::Response fee = choice::response(population, std::vector<double>{0.0, 0.0, 1.0});
  const choice::Response incentives = choice::response(population, std::vector<double>{1.0, 1.0, 0.0});
  for (Eigen::Index l = 0; l < 3; ++l) EXPECT_NEAR(fee.expected(l), incentives.expected(l), 1e-9);
}

// The scenario's City target, held by each City policy on the abstract plant: the mean City occupancy
// over steps 100-299 of 200 runs within 1 vehicle of 30. The City's binomial floor is ~4.6 vehicles,
// so the window's mean across 200 x 200 correlated draws is known to ~0.1; 1 vehicle leaves room for
// the logit's curvature (the feedforward is exact only for the mean of a linear model), not for a
// policy that misses. Without any policy the City has all 100.
TEST(CityPolicy, PriceAndReliefHoldTheCityAtItsReference) {
  const scenario::Scenario s = scenario::parse_scenario(
      with_city_target("  - {name: price, type: cbd_price, controller: auto}\n"
                       "  - {name: relief, type: cbd_relief, split: jacobian, controller: auto}\n"
                       "  - {name: sfpark, type: cbd_price, rule: {band: 0.1, step: 0.05, limits: {min: 0, max: 10}}}\n"),
      "t.yaml");
  EXPECT_TRUE(s.signal_layout().priced_city());
  loop::EnsembleOptions o;
  o.runs = 200;
  o.steps = 300;
  o.seed = 3;
  o.threads = 2;
  const loop::SignalLayout layout = s.signal_layout();
  const std::size_t city = 4 + 2;  // incentives (2), errors (2), occupancy suburb1, suburb2, city
  const auto mean_city = [&](const std::string& policy) {
    const loop::StepStatistics stats = loop::run_ensemble(
        s.feedback_loop(policy), [&] { return std::make_unique<abstract::AbstractPlant>(s.classes); }, layout, o);
    double sum = 0.0;
    for (std::size_t k = 100; k < 300; ++k) sum += stats.mean(k, city);
    return sum / 200.0;
  };
  ASSERT_EQ(layout.names()[city], "occupancy.city");
  EXPECT_GT(mean_city("none"), 99.0);
  EXPECT_NEAR(mean_city("price"), 30.0, 1.0);
  EXPECT_NEAR(mean_city("relief"), 30.0, 1.0);
  // The band rule only keeps the City inside 30 x (1 +- 0.1); with steps of 0.05 (a utility of 0.5) it
  // arrives by step ~100 (the fee it needs is ~5.2). Steps of 0.25 herd: see docs/policies-and-events.md.
  EXPECT_NEAR(mean_city("sfpark"), 30.0, 1.5);
}


TEST(CityPolicy, ACityPolicyNeedsTheCitysReference) {
  const std::string paper = text_of("scenarios/paper-tuned.yaml");
  EXPECT_NE(problems(paper + "policies:\n  - {name: p, type: cbd_price, controller: auto}\n")
                .find("policies[0].type: a cbd_price policy regulates the City: give it a reference"),
            std::string::npos);
  EXPECT_NE(problems(paper + "events:\n  - {step: 3, city: {reference: 20}}\n").find("events[0].city: expected no City event"),
            std::string::npos);
  EXPECT_NE(problems(with_city_target("  - {name: p, type: cbd_price}\n")).find("expected either controller"), std::string::npos);
  std::string shares = with_city_target("  - {name: p, type: cbd_price, controller: auto}\n");
  shares.replace(shares.find("reference: 30}"), 14, "reference: 30, share: 0.3}");
  EXPECT_NE(problems(shares).find("city.share: give either reference"), std::string::npos);
}

TEST(CityPolicy, AShareOfTheDriversFollowsTheirNumber) {
  std::string text = text_of("scenarios/paper-tuned.yaml");
  text.replace(text.find("city: city\n"), 11, "city: {name: city, share: 0.3}\n");
  text += "events:\n  - {step: 5, classes: {combustion: {count: 180}}}\n  - {step: 9, city: {reference: 50}}\n";
  const scenario::Scenario s = scenario::parse_scenario(text, "t.yaml");
  const loop::FeedbackLoop loop = s.feedback_loop();
  EXPECT_DOUBLE_EQ(loop.city_reference_at(0), 30.0);
  EXPECT_DOUBLE_EQ(loop.city_reference_at(5), 60.0);  // 0.3 x 200 drivers
  EXPECT_DOUBLE_EQ(loop.city_reference_at(9), 50.0);
}

}  // namespace
}  // namespace ergopark
