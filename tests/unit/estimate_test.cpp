// ergopark estimate: data and model reading, the logit against Biogeme's Swissmetro test_01, and
// self-consistency on simulated choices (the mixed logit: estimate_mixture_test.cpp).
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/model.hpp"
#include "random/random.hpp"
#include "unit/estimate_testing.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace ergopark::estimate {
namespace {

using test_support::find;
using test_support::kSwissmetro;
using test_support::problem_of;

const std::string kLogitModel = ERGOPARK_SOURCE_DIR "/scenarios/estimation/swissmetro-logit.yaml";

TEST(DataTable, ReadsTabsSpacesAndCsv) {
  const DataTable tabs = parse_table("A\tB  C\n1\t2 3\n4\t5\t6\n", "t.dat");
  ASSERT_EQ(tabs.names, (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_EQ(tabs.columns[2][1], 6.0);
  EXPECT_EQ(tabs.lines[1], 3);
  const DataTable csv = parse_table("A,B\r\n1.5, -2e3\r\n", "t.csv");
  EXPECT_EQ(csv.columns[1][0], -2000.0);
}

TEST(DataTable, NamesLineAndColumnOfABadCell) {
  EXPECT_EQ(problem_of([] { parse_table("A\tB\n1\t2\n3\tx7\n", "t.dat"); }), "t.dat:3:3: column B: expected a number, found 'x7'");
  EXPECT_EQ(problem_of([] { parse_table("A,B\n1\n", "t.csv"); }), "t.csv:2:1: expected 2 cells (as the header names), found 1");
}

const char* kTiny = R"(choice: C
parameters:
  ASC: 0
  B: 0
alternatives:
  - {name: a, id: 1, utility: {ASC: 1, B: X1}}
  - {name: b, id: 2, available: AV2, utility: {B: X2}}
)";

TEST(Model, ErrorsNameTheFileLineAndColumn) {
  const DataTable t = parse_table("C X1 X2 AV2\n1 1 2 1\n2 0 1 0\n", "d.dat");
  const ModelSpec m = parse_model(kTiny, "m.yaml");
  EXPECT_EQ(problem_of([&] { make_design(m, t); }), "d.dat:3:1: C = 2: the chosen alternative b is not available (AV2 is 0)");
  std::string unknown_column = kTiny;
  unknown_column.replace(unknown_column.find("B: X2"), 5, "B: X9 * 2");
  EXPECT_EQ(problem_of([&] { make_design(parse_model(unknown_column, "m.yaml"), t); }),
            "m.yaml:7:51: alternatives[1].utility.B: 'X9' is not a column of d.dat");
  std::string unknown_parameter = kTiny;
  unknown_parameter.replace(unknown_parameter.find("{B: X2}"), 7, "{BETA: X2}");
  EXPECT_EQ(problem_of([&] { parse_model(unknown_parameter, "m.yaml"); }),
            "m.yaml:7:48: alternatives[1].utility.BETA: 'BETA' is not a parameter (expected one of `parameters:`)");
}

TEST(Model, ANonIdentifiedParameterIsNamed) {
  const DataTable t = parse_table("C X1 X2 AV2\n1 1 2 1\n2 0 1 1\n1 3 1 1\n2 1 0 1\n", "d.dat");
  std::string model = kTiny;
  model.replace(model.find("  B: 0\n"), 7, "  B: 0\n  UNUSED: 0\n");
  const ModelSpec m = parse_model(model, "m.yaml");
  const Design d = make_design(m, t);
  EXPECT_EQ(problem_of([&] { estimate(m, d, {}); }),
            "m.yaml:5:3: parameters.UNUSED: UNUSED is not identified: the log-likelihood does not change with it (the "
            "Hessian is singular); fix it or give it a utility term");
}

// Biogeme's test_01: LL -5331.252006978 (Larch's and Biogeme's saved runs agree to 1e-8), estimates and
// standard errors from its report. Targets: LL within 0.001, estimates within 0.001, robust standard
// errors within 1 %.
TEST(SwissmetroLogit, MatchesBiogemeTest01) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kLogitModel);
  const Design d = make_design(m, read_table(kSwissmetro));
  EXPECT_EQ(d.observations(), 6768u);
  EXPECT_EQ(d.excluded, 10728u - 6768u);
  const Results r = estimate(m, d, {});
  EXPECT_NEAR(r.final_log_likelihood, -5331.252007, 0.001);
  EXPECT_TRUE(r.fit.optimiser.converged) << r.fit.optimiser.message;
  EXPECT_LE(r.fit.optimiser.iterations, 10u);
  struct Expected { const char* name; double value, std_err, robust; };
  for (const Expected& e : {Expected{"ASC_CAR", -0.15463, 0.0432, 0.0582}, Expected{"ASC_TRAIN", -0.7012, 0.0549, 0.0826},
                            Expected{"B_COST", -1.08379, 0.0518, 0.06822}, Expected{"B_TIME", -1.27785, 0.0569, 0.1043}}) {
    const ParameterEstimate& p = find(r.fit, e.name);
    EXPECT_NEAR(p.value, e.value, 0.001) << e.name;
    EXPECT_NEAR(p.std_err, e.std_err, 0.01 * e.std_err + 5e-5) << e.name;
    EXPECT_NEAR(p.robust_std_err, e.robust, 0.01 * e.robust) << e.name;
  }
  EXPECT_NEAR(r.null_log_likelihood, -6964.663, 0.001);
  EXPECT_NEAR(r.rho_square, 1.0 - 5331.252007 / 6964.663, 1e-5);
  EXPECT_TRUE(find(r.fit, "ASC_SM").fixed);
  // Shares: a logit with constants reproduces the observed shares exactly (its first-order conditions).
  for (const Share& s : r.shares) EXPECT_NEAR(s.predicted, s.observed, 1e-8) << s.alternative;
}

// Self-consistency: choices simulated from known parameters give them back within their standard
// errors. 400 samples of 1500 observations, 3 alternatives (one unavailable in a fifth of them), weights
// off; the 95 % intervals (classical and robust) must cover each true parameter in 95 % +- 3 binomial
// standard errors (1.1 %: 91.7 % to 98.3 %) of the samples.
TEST(SelfConsistency, IntervalsCoverTheTruth) {
  const ModelSpec m = parse_model(R"(choice: C
parameters: {ASC_B: 0, ASC_C: 0, B_TIME: 0, B_COST: 0}
alternatives:
  - {name: a, id: 1, utility: {B_TIME: TA, B_COST: CA}}
  - {name: b, id: 2, utility: {ASC_B: 1, B_TIME: TB, B_COST: CB}}
  - {name: c, id: 3, available: AVC, utility: {ASC_C: 1, B_TIME: TC, B_COST: CC}}
)", "simulated.yaml");
  const std::array<double, 4> truth{0.3, -0.5, -1.2, -0.8};
  constexpr int kSamples = 400, kObservations = 1500;
  std::array<int, 4> covered{}, robust_covered{};
  for (int s = 0; s < kSamples; ++s) {
    random::Rng rng = random::make_rng(2024, static_cast<std::uint64_t>(s));
    std::string data = "C TA TB TC CA CB CC AVC\n";
    for (int n = 0; n < kObservations; ++n) {
      std::array<double, 6> x{};
      for (double& v : x) v = 2.0 * random::uniform01(rng);
      const bool c_available = random::uniform01(rng) > 0.2;
      std::array<double, 3> v{truth[2] * x[0] + truth[3] * x[3], truth[0] + truth[2] * x[1] + truth[3] * x[4],
                              truth[1] + truth[2] * x[2] + truth[3] * x[5]};
      double total = std::exp(v[0]) + std::exp(v[1]) + (c_available ? std::exp(v[2]) : 0.0);
      const double u = random::uniform01(rng) * total;
      const int choice = u < std::exp(v[0]) ? 1 : u < std::exp(v[0]) + std::exp(v[1]) || !c_available ? 2 : 3;
      data += fmt::format("{} {} {} {} {} {} {} {}\n", choice, x[0], x[1], x[2], x[3], x[4], x[5], c_available ? 1 : 0);
    }
    const Results r = estimate(m, make_design(m, parse_table(data, "simulated.dat")), {});
    for (std::size_t k = 0; k < 4; ++k) {
      const ParameterEstimate& p = r.fit.parameters[k];
      covered[k] += std::abs(p.value - truth[k]) < 1.959964 * p.std_err;
      robust_covered[k] += std::abs(p.value - truth[k]) < 1.959964 * p.robust_std_err;
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(covered[k] / double(kSamples), 0.95, 0.033) << k;
    EXPECT_NEAR(robust_covered[k] / double(kSamples), 0.95, 0.033) << k;
  }
}

}  // namespace
}  // namespace ergopark::estimate
