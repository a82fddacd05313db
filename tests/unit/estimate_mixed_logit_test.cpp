// ergopark estimate's mixed logit on small simulated data (fast; Swissmetro: estimate_mixture_test.cpp):
// the draws (the normal quantile against Boost.Math, MLHS's strata), the analytic gradient and Hessian
// against differences for every distribution, with and without a panel, by simulation and quadrature,
// the two-coefficient quadrature against an independent tensor rule, and results independent of threads.
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/mixed_logit.hpp"
#include "estimate/model.hpp"
#include "estimate_reference.hpp"
#include "random/random.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ergopark::estimate {
namespace {

// AS 241 against Boost.Math over a grid of the centre and both tails down to 1e-300: within 4 ulps
// (relative 1e-15; both are accurate to about an ulp, so more would be an error in a coefficient).
TEST(MixedLogitDraws, NormalQuantileMatchesBoost) {
  const boost::math::normal_distribution<double> normal;
  std::vector<double> us;
  for (int k = 1; k < 20000; ++k) us.push_back(k / 20000.0);
  for (double e = 1.0; e <= 300.0; e += 0.25) us.push_back(std::pow(10.0, -e));
  for (double e = 1.0; e <= 15.5; e += 0.25) us.push_back(1.0 - std::pow(10.0, -e));
  us.push_back(0x1.0p-53);
  us.push_back(1.0 - 0x1.0p-53);
  for (double u : us) {
    const double expected = boost::math::quantile(normal, u);
    EXPECT_NEAR(normal_quantile(u), expected, 1e-15 * std::abs(expected) + 1e-300) << u;
  }
  EXPECT_EQ(normal_quantile(0.5), 0.0);
}

// The incremental Halton points against the definition digit by digit, across carries in every base
// used, from 1 and from far along (individual i's draws start at i R + 1): within 1e-15 relative (the
// definition rounds at each of up to 27 digits, so it is the less accurate one; a wrong digit or carry
// would be off by 1/base^M or more).
TEST(MixedLogitDraws, HaltonPointsMatchTheDefinition) {
  for (unsigned base : {2u, 3u, 5u, 7u, 53u})
    for (std::uint64_t first : {std::uint64_t{1}, std::uint64_t{67'670'001}}) {
      const Eigen::ArrayXd u = halton_points(first, 3000, base);
      for (std::uint64_t k = 0; k < 3000; ++k) {
        const double expected = van_der_corput(first + k, base);
        EXPECT_NEAR(u(static_cast<Eigen::Index>(k)), expected, 1e-15 * expected) << base << " " << first + k;
      }
    }
}

// MLHS: one point in each interval [k / R, (k + 1) / R) per individual and dimension, in a shuffled
// order, the same for the same (seed, individual, dimension) and another for another.
TEST(MixedLogitDraws, MlhsIsStratifiedShuffledAndSeeded) {
  constexpr std::size_t R = 1000;
  for (std::size_t individual : {0u, 1u, 977u})
    for (std::size_t dimension : {0u, 1u}) {
      const Eigen::ArrayXd u = mlhs(R, 7, individual, dimension);
      ASSERT_EQ(u.size(), static_cast<Eigen::Index>(R));
      std::vector<double> sorted(u.begin(), u.end());
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t k = 0; k < R; ++k) EXPECT_EQ(std::floor(sorted[k] * R), static_cast<double>(k)) << k;
      // A shuffle leaves fewer than a handful of points in place (1 expected), never most of them.
      std::size_t in_place = 0;
      for (std::size_t k = 0; k < R; ++k) in_place += u(static_cast<Eigen::Index>(k)) == sorted[k];
      EXPECT_LT(in_place, 10u);
      EXPECT_TRUE((mlhs(R, 7, individual, dimension) == u).all());
      EXPECT_FALSE((mlhs(R, 8, individual, dimension) == u).all());
      EXPECT_FALSE((mlhs(R, 7, individual + 1, dimension) == u).all());
    }
}

// Choices of `individuals` individuals of 3 rows each (column ID) among 3 alternatives (the third
// unavailable in a fifth of the rows), times and costs uniform on [0, 2), from a logit whose time
// coefficient varies by individual.
DataTable simulated(int individuals, std::uint64_t seed) {
  random::Rng rng = random::make_rng(seed, 0);
  std::string data = "ID C TA TB TC CA CB CC AVC\n";
  for (int i = 0; i < individuals; ++i) {
    const double time = -1.0 + 0.8 * random::standard_normal(rng);
    for (int t = 0; t < 3; ++t) {
      std::array<double, 6> x{};
      for (double& v : x) v = 2.0 * random::uniform01(rng);
      const bool c_available = random::uniform01(rng) > 0.2;
      const std::array<double, 3> v{time * x[0] - 0.8 * x[3], 0.3 + time * x[1] - 0.8 * x[4], -0.5 + time * x[2] - 0.8 * x[5]};
      const double a = std::exp(v[0]), b = std::exp(v[1]), total = a + b + (c_available ? std::exp(v[2]) : 0.0);
      const double u = random::uniform01(rng) * total;
      const int choice = u < a ? 1 : u < a + b || !c_available ? 2 : 3;
      data += fmt::format("{} {} {} {} {} {} {} {} {}\n", i, choice, x[0], x[1], x[2], x[3], x[4], x[5], c_available ? 1 : 0);
    }
  }
  return parse_table(data, "simulated.dat");
}

// The simulated data's model with random time and cost coefficients; `random` and `integration` are
// YAML flow maps.
ModelSpec mixed_model(const std::string& random, const std::string& integration, bool panel) {
  return parse_model(fmt::format(R"(choice: C
{}parameters: {{ASC_B: 0, ASC_C: 0, B_TIME: -1, B_TIME_S: 0.8, B_COST: 0.5, B_COST_S: 0.4}}
random: {}
integration: {}
alternatives:
  - {{name: a, id: 1, utility: {{B_TIME: TA, B_COST: -CA}}}}
  - {{name: b, id: 2, utility: {{ASC_B: 1, B_TIME: TB, B_COST: -CB}}}}
  - {{name: c, id: 3, available: AVC, utility: {{ASC_C: 1, B_TIME: TC, B_COST: -CC}}}}
)", panel ? "panel: ID\n" : "", random, integration), "mixed.yaml");
}

// A point away from the start values (and from any optimum), every parameter free.
Eigen::VectorXd test_point() {
  Eigen::VectorXd theta(6);
  theta << 0.2, -0.4, -1.1, 0.7, -0.3, 0.5;
  return theta;
}

// The analytic gradient against central differences of the log-likelihood, and the analytic Hessian
// against central differences of the analytic gradient: steps of 1e-5 leave a truncation error of order
// 1e-10 and a rounding error of order 1e-16 |LL| / 1e-5 ~ 1e-9 here, so 1e-6 relative (at least 1e-6)
// would catch any wrong term while passing the differences' own error.
void expect_derivatives_match(const Likelihood& f, const Eigen::VectorXd& theta) {
  const Evaluation e = f.evaluate(theta, Need::hessian);
  const Evaluation plain = f.evaluate(theta, Need::value_and_gradient);
  EXPECT_EQ(plain.value, e.value);
  for (Eigen::Index k = 0; k < theta.size(); ++k) {
    Eigen::VectorXd up = theta, down = theta;
    up(k) += 1e-5;
    down(k) -= 1e-5;
    const Evaluation hi = f.evaluate(up, Need::value_and_gradient), lo = f.evaluate(down, Need::value_and_gradient);
    const double slope = (hi.value - lo.value) / 2e-5;
    EXPECT_NEAR(e.gradient(k), slope, 1e-6 * std::max(1.0, std::abs(slope))) << k;
    const Eigen::VectorXd column = (hi.gradient - lo.gradient) / 2e-5;
    for (Eigen::Index l = 0; l < theta.size(); ++l)
      EXPECT_NEAR(e.hessian(l, k), column(l), 1e-6 * std::max(1.0, std::abs(column(l)))) << l << ", " << k;
  }
}

struct DerivativeCase {
  const char* name;
  const char* random;
  const char* integration;
  bool panel;
};

class MixedLogitDerivatives : public testing::TestWithParam<DerivativeCase> {};

TEST_P(MixedLogitDerivatives, AnalyticHessianMatchesDifferences) {
  const DerivativeCase& c = GetParam();
  const ModelSpec m = mixed_model(c.random, c.integration, c.panel);
  const Design d = make_design(m, simulated(8, 3));
  const MixedLikelihood f(m, d, m.integration, 2);
  expect_derivatives_match(f, test_point());
}

INSTANTIATE_TEST_SUITE_P(
    Distributions, MixedLogitDerivatives,
    testing::Values(
        DerivativeCase{"NormalAndLognormalPanelHalton", "{B_TIME: {distribution: normal, spread: B_TIME_S}, B_COST: {distribution: lognormal, spread: B_COST_S}}",
                       "{method: simulation, draws: 300, seed: 2}", true},
        DerivativeCase{"UniformMlhs", "{B_TIME: {distribution: uniform, spread: B_TIME_S}}",
                       "{method: simulation, draws: 300, seed: 2, sequence: mlhs}", false},
        DerivativeCase{"LognormalQuadrature", "{B_COST: {distribution: lognormal, spread: B_COST_S}}",
                       "{method: quadrature, tolerance: 1e-12}", true},
        DerivativeCase{"NormalAndUniformQuadrature", "{B_TIME: {distribution: normal, spread: B_TIME_S}, B_COST: {distribution: uniform, spread: B_COST_S}}",
                       "{method: quadrature, tolerance: 1e-12}", true}),
    [](const testing::TestParamInfo<DerivativeCase>& param) { return std::string(param.param.name); });

// The reference at theta for B_TIME normal and B_COST uniform, by a tensor rule independent of the
// adaptive one: the trapezoid rule on z1 in [-10, 10] (401 points; exponentially accurate for a smooth
// integrand weighted by the normal's density) times 40-point Gauss-Legendre on z2 in [-1, 1].
Reference tensor_reference(const Design& d, const Eigen::VectorXd& theta) {
  using GL = boost::math::quadrature::gauss<double, 40>;
  std::vector<std::pair<double, double>> z2;  // node, weight (the density 1/2 included)
  for (std::size_t a = 0; a < GL::abscissa().size(); ++a) {
    z2.emplace_back(GL::abscissa()[a], 0.5 * GL::weights()[a]);
    if (GL::abscissa()[a] != 0.0) z2.emplace_back(-GL::abscissa()[a], 0.5 * GL::weights()[a]);
  }
  std::vector<std::pair<double, Eigen::VectorXd>> points;
  constexpr int kPoints = 401;
  const double h = 20.0 / (kPoints - 1);
  for (int q = 0; q < kPoints; ++q)
    for (const auto& [z, weight] : z2) {
      const double z1 = -10.0 + h * q;
      Eigen::VectorXd at = theta;
      at(2) = theta(2) + theta(3) * z1;
      at(4) = theta(4) + theta(5) * z;
      points.emplace_back(weight * h * std::exp(-0.5 * z1 * z1) / std::sqrt(2.0 * M_PI), at);
    }
  return reference_integral(d, points);
}

// Two random coefficients by adaptive 2-D quadrature against the tensor rule: within 1e-8 (each
// individual's integral is exact to 1e-12 relative, 100 of them). Simulation with 20,000 draws, Halton
// and MLHS, agrees within 3 of its standard errors (Monte Carlo's, from the reference's variance: both
// sequences do better than independent draws).
TEST(MixedLogitQuadrature, TwoCoefficientsMatchATensorRuleAndSimulation) {
  const std::string random = "{B_TIME: {distribution: normal, spread: B_TIME_S}, B_COST: {distribution: uniform, spread: B_COST_S}}";
  const ModelSpec m = mixed_model(random, "{method: quadrature, tolerance: 1e-12}", true);
  const Design d = make_design(m, simulated(100, 5));
  const Eigen::VectorXd theta = test_point();
  const Reference reference = tensor_reference(d, theta);
  const MixedLikelihood quadrature(m, d, m.integration, 2);
  EXPECT_NEAR(quadrature.evaluate(theta, Need::value_and_gradient).value, reference.log_likelihood, 1e-8);
  for (const char* sequence : {"halton", "mlhs"}) {
    const ModelSpec s = mixed_model(random, fmt::format("{{method: simulation, draws: 20000, seed: 1, sequence: {}}}", sequence), true);
    const MixedLikelihood simulation(s, d, s.integration, 2);
    EXPECT_NEAR(simulation.evaluate(theta, Need::value_and_gradient).value, reference.log_likelihood,
                3.0 * std::sqrt(reference.simulation_variance / 20000.0))
        << sequence;
  }
}

// The same log-likelihood, gradient and Hessian, bit for bit, for 1, 2 or 3 threads (fixed blocks
// summed in order), with both sequences and by quadrature.
TEST(MixedLogitDeterminism, ResultsDoNotDependOnThreads) {
  const DataTable table = simulated(150, 9);
  for (const char* integration : {"{method: simulation, draws: 200, seed: 4}", "{method: simulation, draws: 200, seed: 4, sequence: mlhs}",
                                  "{method: quadrature, tolerance: 1e-10}"}) {
    const ModelSpec m = mixed_model("{B_TIME: {distribution: normal, spread: B_TIME_S}}", integration, true);
    const Design d = make_design(m, table);
    const Evaluation one = MixedLikelihood(m, d, m.integration, 1).evaluate(test_point(), Need::hessian);
    for (std::size_t threads : {2u, 3u}) {
      const Evaluation many = MixedLikelihood(m, d, m.integration, threads).evaluate(test_point(), Need::hessian);
      EXPECT_EQ(many.value, one.value) << integration;
      EXPECT_TRUE(many.gradient == one.gradient) << integration;
      EXPECT_TRUE(many.hessian == one.hessian) << integration;
      EXPECT_TRUE(many.scores == one.scores) << integration;
    }
  }
}

}  // namespace
}  // namespace ergopark::estimate
