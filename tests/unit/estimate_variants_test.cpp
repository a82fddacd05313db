// ergopark estimate's variants of the Swissmetro logit against Biogeme's published results: weights
// (WESML), a scale per segment, a Box-Cox transform; and the nonlinear utilities' analytic derivatives
// against central differences.
//
// Anchors, from github.com/michelbierlaire/biogeme:
//   - weights: tests/swissmetro/test_02.py (LL) and tests/old_syntax/swissmetro/b02weight.html at commit
//     8e22bb6a95ba1fa1ff799d9bae39ee9ded5074d9 (estimates and robust errors, printed to 3 digits);
//     docs/source/examples/swissmetro/saved_html/b02_weight.html at a3a6fac712727643c867f4d88f75e319c5760a93
//     (the example's later weights, which do not sum to the sample size);
//   - scale and Box-Cox: docs/source/examples/swissmetro/saved_results/{b03_scale,b08_boxcox}.yaml at
//     a3a6fac712727643c867f4d88f75e319c5760a93 (biogeme 3.3.4): the estimates in full precision; the
//     standard errors computed from the saved Hessian H and BHHH matrix B, sqrt diag (-H)^-1 (classical)
//     and sqrt diag H^-1 B H^-1 (robust), which reproduce the reports' printed 3 digits.
// Targets: LL within 0.001; estimates within 0.001 (or half a unit of Biogeme's last printed digit);
// standard errors within 1 %.
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/model.hpp"
#include "random/random.hpp"
#include "unit/estimate_testing.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace ergopark::estimate {
namespace {

using test_support::find;
using test_support::kSwissmetro;
using test_support::problem_of;

const std::string kScenarios = ERGOPARK_SOURCE_DIR "/scenarios/estimation/";

struct Expected {
  const char* name;
  double value, value_tolerance, std_err, robust;  // NAN: not published
};

void expect_estimates(const Results& r, const std::vector<Expected>& expected) {
  EXPECT_TRUE(r.fit.optimiser.converged) << r.fit.optimiser.message;
  for (const Expected& e : expected) {
    const ParameterEstimate* it = &find(r.fit, e.name);
    EXPECT_NEAR(it->value, e.value, e.value_tolerance) << e.name;
    if (!std::isnan(e.std_err)) {
      EXPECT_NEAR(it->std_err, e.std_err, 0.01 * e.std_err) << e.name;
    }
    if (!std::isnan(e.robust)) {
      EXPECT_NEAR(it->robust_std_err, e.robust, 0.01 * e.robust) << e.name;
    }
  }
}

Results estimate_swissmetro(const ModelSpec& m) { return estimate(m, make_design(m, read_table(kSwissmetro)), {}); }

// With weights Biogeme's robust errors are not the WESML sandwich ergopark reports, H^-1 (sum_n w_n^2
// g_n g_n^T) H^-1 (g_n the gradient of log P_n; Manski and Lerman's, the outer products of the scores of
// the weighted log-likelihood), but H^-1 (sum_n w_n g_n g_n^T) H^-1, frequency weights' formula (a row
// counted w_n times; Larch's too), which changes with the weights' scale (all weights times 4 would
// halve every error). 1 to 4 % apart on Swissmetro.
// Biogeme's are computed here from ergopark's Hessian and scores, and compared with its report; ergopark's
// own reported errors differ by design.
std::map<std::string, double> biogeme_weighted_robust(const ModelSpec& m, const Design& d, const Results& r) {
  const Eigen::VectorXd theta = [&] {
    Eigen::VectorXd t(static_cast<Eigen::Index>(r.fit.parameters.size()));
    for (std::size_t k = 0; k < r.fit.parameters.size(); ++k) t(static_cast<Eigen::Index>(k)) = r.fit.parameters[k].value;
    return t;
  }();
  const Eigen::MatrixXd scores = LogitLikelihood(d).evaluate(theta, Need::hessian).scores;  // w_n g_n, no panel
  std::vector<Eigen::Index> free;
  for (std::size_t k = 0; k < m.parameters.size(); ++k)
    if (!m.parameters[k].fixed) free.push_back(static_cast<Eigen::Index>(k));
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(free.size()), static_cast<Eigen::Index>(free.size()));
  for (Eigen::Index n = 0; n < scores.rows(); ++n) {
    Eigen::VectorXd s(static_cast<Eigen::Index>(free.size()));
    for (std::size_t a = 0; a < free.size(); ++a) s(static_cast<Eigen::Index>(a)) = scores(n, free[a]);
    if (d.weight(n) > 0.0) b += s * s.transpose() / d.weight(n);
  }
  const Eigen::MatrixXd c = r.fit.covariance * b * r.fit.covariance;
  std::map<std::string, double> out;
  for (std::size_t a = 0; a < free.size(); ++a)
    out[r.fit.estimated[a]] = std::sqrt(c(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a)));
  return out;
}

// Biogeme's printed robust errors (3 digits) within 1 %, by its formula.
void expect_biogeme_weighted_robust(const ModelSpec& m, const Design& d, const Results& r,
                                    const std::map<std::string, double>& printed) {
  const auto computed = biogeme_weighted_robust(m, d, r);
  for (const auto& [name, value] : printed) EXPECT_NEAR(computed.at(name), value, 0.01 * value) << name;
}

// test_02: Biogeme's weights sum to the 6,768 rows kept, so its LL needs no rescaling. Estimates to
// Biogeme's 3 printed digits (tolerance half a unit of the last); with weights the classical errors
// are not valid and are not compared.
TEST(SwissmetroWeights, MatchesBiogemeTest02) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kScenarios + "swissmetro-weights.yaml");
  const Design d = make_design(m, read_table(kSwissmetro));
  const Results r = estimate(m, d, {});
  EXPECT_NEAR(r.final_log_likelihood, -5273.743, 0.001);
  EXPECT_NEAR(r.null_log_likelihood, -7016.869, 0.001);
  expect_estimates(r, {{"ASC_CAR", -0.114, 0.0005, NAN, NAN}, {"ASC_TRAIN", -0.757, 0.0005, NAN, NAN},
                       {"B_COST", -1.12, 0.005, NAN, NAN}, {"B_TIME", -1.32, 0.005, NAN, NAN}});
  expect_biogeme_weighted_robust(m, d, r, {{"ASC_CAR", 0.0583}, {"ASC_TRAIN", 0.0833}, {"B_COST", 0.0677}, {"B_TIME", 0.104}});
}

// b02_weight's later weights, 0.8890991 (GROUP 2) and 1.2 (GROUP 3), sum to 0.8890991 x 2547 + 1.2 x 4221
// = 7329.735 over the rows kept (2547 of GROUP 2, 4221 of GROUP 3); ergopark rescales them to 6768,
// which leaves the estimates as they are and multiplies the LL by 6768 / 7329.735 (and Biogeme's robust
// errors by sqrt(7329.735 / 6768), its formula not being invariant to the weights' scale).
TEST(SwissmetroWeights, RescaledWeightsMatchBiogemeB02) {
  REQUIRE_SWISSMETRO();
  ModelSpec m = read_model(kScenarios + "swissmetro-weights.yaml");
  m.weight = "0.8890991 * (GROUP == 2) + 1.2 * (GROUP == 3)";
  const Design d = make_design(m, read_table(kSwissmetro));
  const Results r = estimate(m, d, {});
  const double total = 0.8890991 * 2547 + 1.2 * 4221;
  EXPECT_NEAR(d.weight.sum(), 6768.0, 1e-9);
  EXPECT_NEAR(r.final_log_likelihood, -5669.069 * 6768.0 / total, 0.001);
  expect_estimates(r, {{"ASC_CAR", -0.0913, 0.00005, NAN, NAN}, {"ASC_TRAIN", -0.795, 0.0005, NAN, NAN},
                       {"B_COST", -1.14, 0.005, NAN, NAN}, {"B_TIME", -1.35, 0.005, NAN, NAN}});
  std::map<std::string, double> printed{{"ASC_CAR", 0.0561}, {"ASC_TRAIN", 0.0805}, {"B_COST", 0.0646}, {"B_TIME", 0.0993}};
  for (auto& [name, value] : printed) value *= std::sqrt(total / 6768.0);
  expect_biogeme_weighted_robust(m, d, r, printed);
}

TEST(SwissmetroScale, MatchesBiogemeB03) {
  REQUIRE_SWISSMETRO();
  const Results r = estimate_swissmetro(read_model(kScenarios + "swissmetro-scale.yaml"));
  EXPECT_NEAR(r.final_log_likelihood, -4976.690601779, 0.001);
  expect_estimates(r, {{"SCALE_NOT_GROUP3", 0.3573502907, 0.001, 0.0304238, 0.0384168},
                       {"SCALE_GROUP3", 1.4929757852, 0.001, 0.0666261, 0.0754948},
                       {"ASC_TRAIN", -1.2510367217, 0.001, 0.0894513, 0.119768},
                       {"B_TIME", -1.0478200782, 0.001, 0.0579984, 0.0804845},
                       {"ASC_CAR", -0.0429067227, 0.001, 0.0360433, 0.0507876}});
}

// test_03 writes the same model as a scale of 1 for GROUP 2 and an estimated one for GROUP 3, with the
// cost coefficient free: the same LL (Biogeme's test asserts -4976.691 to 2 places).
TEST(SwissmetroScale, TheOtherNormalisationHasTheSameOptimum) {
  REQUIRE_SWISSMETRO();
  ModelSpec m = read_model(kScenarios + "swissmetro-scale.yaml");
  for (Parameter& p : m.parameters) {
    if (p.name == "B_COST") p = Parameter{"B_COST", 0.0, -INFINITY, INFINITY, false, p.place};
    if (p.name == "SCALE_NOT_GROUP3") p.fixed = true;  // at its start, 1
  }
  const Results r = estimate_swissmetro(m);
  EXPECT_NEAR(r.final_log_likelihood, -4976.690601779, 0.001);
  // B_COST is the money-metric model's -1 times its scale (so is its error), SCALE_GROUP3 the ratio of
  // its scales.
  expect_estimates(r, {{"B_COST", -0.3573502907, 0.001, NAN, 0.0384168},
                       {"SCALE_GROUP3", 1.4929757852 / 0.3573502907, 0.001, NAN, NAN}});
}

TEST(SwissmetroBoxCox, MatchesBiogemeB08) {
  REQUIRE_SWISSMETRO();
  const Results r = estimate_swissmetro(read_model(kScenarios + "swissmetro-boxcox.yaml"));
  EXPECT_NEAR(r.final_log_likelihood, -5292.095410778, 0.001);
  expect_estimates(r, {{"ASC_TRAIN", -0.4849730675, 0.001, 0.0613531, 0.0643978},
                       {"B_TIME", -1.6749097004, 0.001, 0.0744124, 0.0765578},
                       {"LAMBDA", 0.5100585119, 0.001, 0.0518891, 0.0773048},
                       {"B_COST", -1.0785345257, 0.001, 0.0520082, 0.0680082},
                       {"ASC_CAR", -0.0046233516, 0.001, 0.0470809, 0.0480083}});
}

// The log of cost (a Box-Cox term with its exponent fixed at 0, so linear: concave) against Larch's
// example 104 (Biogeme publishes no log-cost Swissmetro model): github.com/jpn--/larch,
// doc/example/104_mnl_tranform.rst (classical errors to 4 printed digits) and its test suite's
// test_swissmetro04transforms (LL and estimates in full precision; B_TIME there per minute, here per 100).
// No robust errors published.
TEST(SwissmetroLogCost, MatchesLarch104) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kScenarios + "swissmetro-log-cost.yaml");
  const Design d = make_design(m, read_table(kSwissmetro));
  EXPECT_TRUE(d.linear());
  const Results r = estimate(m, d, {});
  EXPECT_NEAR(r.final_log_likelihood, -5423.299182871572, 0.001);
  expect_estimates(r, {{"ASC_TRAIN", -0.8513254051831449, 0.001, 0.05597, NAN},
                       {"ASC_CAR", -0.2744308889363716, 0.001, 0.04571, NAN},
                       {"B_TIME", -1.0716067643111737, 0.001, 0.05471, NAN},
                       {"B_LOGCOST", -1.036332141437882, 0.001, 0.05946, NAN}});
}

// The transform against its definition: the closed form away from lambda = 0, log x at 0, the series
// between (continuous where they meet, |lambda log x| = 0.5), and derivatives against central differences.
TEST(BoxCox, ValueAndDerivatives) {
  EXPECT_NEAR(boxcox(2.0, 0.0).value, std::log(2.0), 1e-15);
  EXPECT_NEAR(boxcox(2.0, 0.0).d1, 0.5 * std::pow(std::log(2.0), 2), 1e-15);
  EXPECT_NEAR(boxcox(2.0, 0.0).d2, std::pow(std::log(2.0), 3) / 3.0, 1e-15);
  EXPECT_EQ(boxcox(0.0, 0.5).value, 0.0);
  for (const double x : {0.05, 0.7, 1.0, 1.6, 9.0})
    for (const double lambda : {-2.0, -0.3, -1e-7, 0.0, 1e-9, 0.2, 0.51, 1.0, 3.0}) {
      const BoxCox b = boxcox(x, lambda);
      if (lambda != 0.0) {
        EXPECT_NEAR(b.value, std::expm1(lambda * std::log(x)) / lambda, 1e-13 * std::max(1.0, std::abs(b.value)));
      }
      const double h = 1e-5;
      EXPECT_NEAR(b.d1, (boxcox(x, lambda + h).value - boxcox(x, lambda - h).value) / (2 * h), 1e-7 * std::max(1.0, std::abs(b.d1)))
          << x << " " << lambda;
      EXPECT_NEAR(b.d2, (boxcox(x, lambda + h).d1 - boxcox(x, lambda - h).d1) / (2 * h), 1e-7 * std::max(1.0, std::abs(b.d2)))
          << x << " " << lambda;
    }
  // Where the series hands over to the closed form.
  const double x = std::exp(1.0), edge = 0.5;
  const BoxCox below = boxcox(x, std::nextafter(edge, 0.0)), above = boxcox(x, edge);
  EXPECT_NEAR(below.value, above.value, 1e-14);
  EXPECT_NEAR(below.d1, above.d1, 1e-14);
  EXPECT_NEAR(below.d2, above.d2, 1e-13);
}

// The nonlinear logit's analytic gradient and Hessian against central differences, on simulated data
// with a scale of two terms, Box-Cox terms of two alternatives sharing an exponent, and a parameter both
// linear and in the scale (every cross term of the second derivatives). Fixed seed; the differences'
// error is O(h^2) ~ 1e-8 relative, hence the tolerance 1e-6.
TEST(NonlinearLogit, AnalyticDerivativesMatchDifferences) {
  const ModelSpec m = parse_model(R"(choice: C
parameters: {ASC_B: 0, B_T: 0, B_C: 0, L: 1, S1: 1, S2: 1}
scale: {S1: 1, S2: G}
alternatives:
  - {name: a, id: 1, utility: {B_T: {boxcox: TA, lambda: L}, B_C: CA}}
  - {name: b, id: 2, utility: {ASC_B: 1, B_T: {boxcox: TB, lambda: L}, B_C: CB, S2: CB}}
  - {name: c, id: 3, available: AVC, utility: {B_C: CC}}
)", "nonlinear.yaml");
  random::Rng rng = random::make_rng(7, 0);
  std::string data = "C TA TB CA CB CC G AVC\n";
  for (int n = 0; n < 200; ++n) {
    const bool c = random::uniform01(rng) > 0.3;
    const int choice = 1 + static_cast<int>(random::uniform01(rng) * (c ? 3 : 2));
    data += fmt::format("{} {} {} {} {} {} {} {}\n", choice, 2 * random::uniform01(rng), n % 10 == 0 ? 0.0 : 2 * random::uniform01(rng),
                        random::uniform01(rng), random::uniform01(rng), random::uniform01(rng), n % 2, c ? 1 : 0);
  }
  const Design d = make_design(m, parse_table(data, "nonlinear.dat"));
  ASSERT_FALSE(d.linear());
  const LogitLikelihood f(d);
  Eigen::VectorXd theta(6);
  theta << 0.3, -0.8, -1.1, 0.4, 0.7, 0.5;
  const Evaluation e = f.evaluate(theta, Need::hessian);
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    const double h = 1e-5;
    Eigen::VectorXd up = theta, down = theta;
    up(k) += h;
    down(k) -= h;
    const Evaluation eu = f.evaluate(up, Need::hessian), ed = f.evaluate(down, Need::hessian);
    EXPECT_NEAR(e.gradient(k), (eu.value - ed.value) / (2 * h), 1e-6 * std::max(1.0, e.gradient.norm())) << k;
    const Eigen::VectorXd column = (eu.gradient - ed.gradient) / (2 * h);
    for (Eigen::Index l = 0; l < theta.size(); ++l)
      EXPECT_NEAR(e.hessian(l, k), column(l), 1e-6 * std::max(1.0, e.hessian.norm())) << l << "," << k;
  }
  // Scores sum to the gradient.
  const Evaluation s = f.evaluate(theta, Need::hessian);
  EXPECT_LT((s.scores.colwise().sum().transpose() - e.gradient).norm(), 1e-10 * std::max(1.0, e.gradient.norm()));
}

const char* kTiny = R"(choice: C
parameters: {ASC: 0, B: 0, L: 1}
alternatives:
  - {name: a, id: 1, utility: {ASC: 1, B: X1}}
  - {name: b, id: 2, utility: {B: {boxcox: X2, lambda: L}}}
)";

TEST(NonlinearModel, BadInputNamesFileLineAndColumn) {
  const auto with = [](const std::string& from, const std::string& to, const std::string& extra = "") {
    std::string text = kTiny;
    text.replace(text.find(from), from.size(), to);
    return text + extra;
  };
  EXPECT_EQ(problem_of([&] { parse_model(with("lambda: L", "lambda: LL"), "m.yaml"); }),
            "m.yaml:5:56: alternatives[1].utility.B.lambda: 'LL' is not a parameter (expected one of `parameters:`)");
  EXPECT_EQ(problem_of([&] { parse_model(with("lambda: L", "lambda: L, power: 2"), "m.yaml"); }),
            "m.yaml:5:59: alternatives[1].utility.B.power: unknown key; expected one of: boxcox, lambda");
  EXPECT_EQ(problem_of([&] { parse_model(with("{boxcox: X2, lambda: L}", "{lambda: L}"), "m.yaml"); }),
            "m.yaml:5:35: alternatives[1].utility.B.boxcox: missing (required)");
  EXPECT_EQ(problem_of([&] { parse_model(kTiny + std::string("scale: 2\n"), "m.yaml"); }),
            "m.yaml:6:8: scale: expected a mapping of parameters to expressions (the scale is their sum of products), "
            "found '2'");
  EXPECT_EQ(problem_of([&] { parse_model(kTiny + std::string("scale: {S: 1}\n"), "m.yaml"); }),
            "m.yaml:6:9: scale.S: 'S' is not a parameter (expected one of `parameters:`)");
  EXPECT_EQ(problem_of([&] { parse_model(kTiny + std::string("scale: {L: {boxcox: X1, lambda: L}}\n"), "m.yaml"); }).substr(0, 60),
            "m.yaml:6:12: scale.L: expected an expression over the data's");
  EXPECT_EQ(problem_of([&] {
              parse_model(with("L: 1}", "L: 1, S: 0}", "random: {B: {distribution: normal, spread: S}}\n"), "m.yaml");
            }),
            "m.yaml:6:9: random: random coefficients do not combine with Box-Cox terms yet: the mixed logit's "
            "utilities are linear");
  // A fixed exponent makes the term an ordinary regressor: random coefficients are fine.
  const ModelSpec fixed = parse_model(with("L: 1}", "L: {start: 0, fixed: true}, S: 1}", "random: {B: {distribution: normal, spread: S}}\n"), "m.yaml");
  const Design linear = make_design(fixed, parse_table("C X1 X2\n1 1 2\n2 0 0\n", "d.dat"));
  EXPECT_TRUE(linear.linear());
  EXPECT_DOUBLE_EQ(linear.x(1, 1), std::log(2.0));  // observation 0, alternative b, parameter B
  EXPECT_DOUBLE_EQ(linear.x(3, 1), 0.0);            // Box-Cox of 0
  const ModelSpec m = parse_model(kTiny, "m.yaml");
  EXPECT_EQ(problem_of([&] { make_design(m, parse_table("C X1 X2\n1 1 2\n2 0 -1\n", "d.dat")); }),
            "d.dat:3:1: X2 (m.yaml:5) is -1 on this row: Box-Cox needs 0 or more");
}

}  // namespace
}  // namespace ergopark::estimate
