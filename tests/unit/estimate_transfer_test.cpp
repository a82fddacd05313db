// Estimated tastes into a scenario (estimate/transfer.hpp): the class written chooses as the estimate,
// the rest of the file stays, and what cannot be transferred is named.
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/model.hpp"
#include "estimate/transfer.hpp"
#include "random/random.hpp"
#include "scenario/input_error.hpp"
#include "scenario/rewrite.hpp"
#include "scenario/scenario.hpp"
#include "support/survey.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace ergopark::estimate {
namespace {

using test::kModel;
using test::kScenario;
using test::kTruth;
using test::survey;

// The estimate written into the scenario (the survey's incentives set to 0 before averaging) makes a
// class whose utilities at any offer are the estimated model's: the City's and each suburb's, with the
// incentive valued at -B_PAY. Numbers are written to 6 significant digits, hence 1e-5.
TEST(Transfer, TheWrittenClassChoosesAsTheEstimate) {
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "transfer.yaml");
  const ModelSpec m = parse_model(kModel, "survey.yaml");
  const DataTable table = survey(s.classes[0], 0, 4000);
  const Design d = make_design(m, table);
  const Results r = estimate(m, d, {});
  const TransferSpec spec{{{"n", "north"}, {"s", "south"}, {"c", "city"}}, "B_PAY", {{"PI1", 0.0}, {"PI2", 0.0}}};
  const TransferredClass t = transfer(m, table, d, r, spec, {"north", "south", "city"});
  const std::string text = scenario_text(s, {true, false}, t, "# estimated\n", "CHF");
  const scenario::Scenario written = scenario::parse_scenario(text, "written.yaml");
  EXPECT_EQ(written.currency, "CHF");
  EXPECT_NE(text.find(std::string(scenario::kEstimationBlock.begin) + "\n# estimated\n" + scenario::kEstimationBlock.end +
                      "\nclasses:\n  # commuters by car\n  - name: car\n    count: 100\n    bias: 0\n"),
            std::string::npos)
      << text;
  // The other class, and everything outside the classes, stay as they were.
  EXPECT_NE(text.find("  - {name: van, count: 10, bias: 0, incentive_weight: 1, utility: {north: 0, south: 0, city: 0}}\n"
                      "ensemble: {runs: 10, steps: 10, seed: 1}\n"),
            std::string::npos);
  EXPECT_EQ(written.classes[1].attribute_utility, s.classes[1].attribute_utility);

  random::Rng no_tastes = random::make_rng(1, 0);
  const std::vector<choice::DriverClass> car{written.classes[0]};
  const choice::Population population(car, no_tastes);
  for (const std::array<double, 2> offer : {std::array<double, 2>{0, 0}, {0.5, 1.5}, {3, 0.2}}) {
    std::array<double, 3> u{};
    population.driver_utilities(0, offer, u);
    for (std::size_t j = 0; j < 2; ++j)
      EXPECT_NEAR(u[j] - u[2], r.fit.parameters[j].value - r.fit.parameters[2].value * offer[j], 1e-5) << j;
  }
  // And that is the truth within the estimate's error (about 0.05 on each at 4000 choices).
  EXPECT_NEAR(t.incentive_weight, -kTruth[2], 3 * r.fit.parameters[2].robust_std_err);

  // Writing again replaces the block: the same estimate gives the same file.
  const scenario::Scenario again = scenario::parse_scenario(text, "written.yaml");
  EXPECT_EQ(scenario_text(again, {true, false}, t, "# estimated\n", "CHF"), text);
}

// What cannot be transferred is refused naming the option, before anything is estimated.
TEST(Transfer, BadMappingsAreNamed) {
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "transfer.yaml");
  const ModelSpec m = parse_model(kModel, "survey.yaml");
  const DataTable table = survey(s.classes[0], 0, 10);
  const std::vector<std::string> locations{"north", "south", "city"};
  const auto problem = [&](const TransferSpec& spec) {
    try {
      check_transfer(m, table, spec, locations);
    } catch (const scenario::InputError& e) {
      return e.problems().front().to_string();
    }
    return std::string("no error");
  };
  const std::vector<std::pair<std::string, std::string>> good{{"n", "north"}, {"s", "south"}, {"c", "city"}};
  EXPECT_EQ(problem({good, "B_PAY", {}}), "no error");
  EXPECT_EQ(problem({{{"n", "north"}, {"x", "south"}, {"c", "city"}}, "B_PAY", {}}),
            "command line: --map: 'x' is not an alternative of survey.yaml (expected one of n, s, c)");
  EXPECT_EQ(problem({{{"n", "north"}, {"s", "west"}, {"c", "city"}}, "B_PAY", {}}),
            "command line: --map: 'west' is not a location of the scenario (expected one of north, south, city)");
  EXPECT_EQ(problem({{{"n", "north"}, {"s", "north"}, {"c", "city"}}, "B_PAY", {}}),
            "command line: --map: north is mapped twice (n and s)");
  EXPECT_EQ(problem({{{"n", "north"}, {"c", "city"}}, "B_PAY", {}}),
            "command line: --map: no alternative is mapped to south (every location needs one: --map ALTERNATIVE=south)");
  EXPECT_EQ(problem({good, "B_PAID / 100", {}}).substr(0, 42), "command line: --cost: 'B_PAID / 100': Unex");
  EXPECT_EQ(problem({good, "B_PAY", {{"PI3", 0.0}}}), "command line: --at: 'PI3' is not a column of survey.dat");
  // A cost that is not a loss at the estimates cannot be an incentive's weight.
  const Design d = make_design(m, table);
  const Results r = estimate(m, make_design(m, survey(s.classes[0], 0, 2000)), {});
  try {
    transfer(m, table, d, r, {good, "-B_PAY", {}}, locations);
    ADD_FAILURE() << "a positive cost was accepted";
  } catch (const scenario::InputError& e) {
    EXPECT_NE(e.problems().front().message.find("expected the utility of one unit of money paid, which is negative"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace ergopark::estimate
