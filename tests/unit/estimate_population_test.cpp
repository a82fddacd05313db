// Self-consistency through ergopark's own population: the choices a scenario's drivers make at random
// incentives give back their class (logit), and their tastes when these vary (panel mixed logit).
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/model.hpp"
#include "estimate/transfer.hpp"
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

// 400 surveys of 2000 choices: the 95 % intervals (classical and robust) cover each true parameter in
// 95 % +- 3 binomial standard errors (1.1 %: 91.7 % to 98.3 %) of them. A population that sampled
// from other probabilities than its logit (or an estimator that mis-states its errors) fails this.
TEST(SelfConsistency, TheScenariosOwnDriversGiveBackTheirClass) {
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "transfer.yaml");
  const ModelSpec m = parse_model(kModel, "survey.yaml");
  constexpr int kSamples = 400;
  std::array<int, 3> covered{}, robust_covered{};
  for (int sample = 0; sample < kSamples; ++sample) {
    const Results r = estimate(m, make_design(m, survey(s.classes[0], static_cast<std::uint64_t>(sample), 2000)), {});
    for (std::size_t k = 0; k < 3; ++k) {
      const ParameterEstimate& p = r.fit.parameters[k];
      covered[k] += std::abs(p.value - kTruth[k]) < 1.959964 * p.std_err;
      robust_covered[k] += std::abs(p.value - kTruth[k]) < 1.959964 * p.robust_std_err;
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(covered[k] / double(kSamples), 0.95, 0.033) << m.parameters[k].name;
    EXPECT_NEAR(robust_covered[k] / double(kSamples), 0.95, 0.033) << m.parameters[k].name;
  }
}

// The same with tastes that vary between drivers (the class's taste.incentive_weight_sd: a mixed logit),
// each driver surveyed on 8 days with one taste for all of them (a panel): 300 drivers, 60 surveys. The
// panel mixed logit by quadrature must cover the money weight's mean and spread in 95 % of them +- 3
// binomial standard errors (2.8 %: at least 86.6 %), and the class written from the estimate has that
// spread as its incentive_weight_sd. A population that drew no spread or another one, or a spread
// estimated with a bias, fails this. (Rows read as independent give the same estimates in the limit:
// each row's probability is the same integral; the panel is what makes them efficient.)
TEST(SelfConsistency, TheDriversTastesComeBackFromAPanel) {
  const scenario::Scenario s = scenario::parse_scenario(kScenario, "transfer.yaml");
  choice::DriverClass truth = s.classes[0];
  truth.count = 300;
  truth.taste.incentive_weight_sd = 0.6;
  std::string model = kModel;
  model.replace(model.find("B_PAY: 0}"), 9, "B_PAY: 0, B_PAY_S: 0.3}\npanel: ID\nrandom: {B_PAY: {distribution: normal, spread: B_PAY_S}}\nintegration: {method: quadrature, tolerance: 1e-6}");
  const ModelSpec m = parse_model(model, "panel.yaml");
  constexpr int kSamples = 60;
  int mean_covered = 0, spread_covered = 0;
  for (int sample = 0; sample < kSamples; ++sample) {
    const DataTable table = survey(truth, static_cast<std::uint64_t>(sample), 300 * 8);
    const Design d = make_design(m, table);
    const Results r = estimate(m, d, {2, ""});
    const ParameterEstimate &mean = r.fit.parameters[2], &spread = r.fit.parameters[3];
    mean_covered += std::abs(mean.value - kTruth[2]) < 1.959964 * mean.robust_std_err;
    spread_covered += std::abs(std::abs(spread.value) - 0.6) < 1.959964 * spread.robust_std_err;
    if (sample > 0) continue;
    const TransferSpec spec{{{"n", "north"}, {"s", "south"}, {"c", "city"}}, "B_PAY", {{"PI1", 0.0}, {"PI2", 0.0}}};
    const TransferredClass t = transfer(m, table, d, r, spec, {"north", "south", "city"});
    EXPECT_NEAR(t.incentive_weight, -mean.value, 1e-9);
    EXPECT_NEAR(t.incentive_weight_sd, std::abs(spread.value), 1e-9);
    EXPECT_TRUE(t.not_carried.empty());
  }
  EXPECT_GE(mean_covered / double(kSamples), 0.866);
  EXPECT_GE(spread_covered / double(kSamples), 0.866);
}

}  // namespace
}  // namespace ergopark::estimate
