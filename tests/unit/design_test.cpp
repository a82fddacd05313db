// Operating point, linearised closed loop and mean-field herding, against what can be derived by hand.
#include "design/closed_loop.hpp"
#include "design/mean_field.hpp"
#include "design/operating_point.hpp"
#include "control/state_space.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

namespace ergopark::design {
namespace {

choice::Population paper_population() {
  random::Rng unused = random::make_rng(0, 0);
  const auto classes = test_support::paper_classes();
  return choice::Population(classes, unused);
}

const std::vector<std::optional<control::Limits>> kNoLimits(2);

TEST(OperatingPoint, MeetsEveryReferenceTogether) {
  const choice::Population p = paper_population();
  const std::vector<double> r{25.0, 35.0};
  const OperatingPoint op = operating_point(p, r, kNoLimits);
  EXPECT_TRUE(op.unreachable.empty());
  EXPECT_NEAR(op.response.expected(0), 25.0, 1e-6);
  EXPECT_NEAR(op.response.expected(1), 35.0, 1e-6);
  // The floor is the binomial std at the operating point: drivers choose independently, so
  // Var[y_1] = sum over classes of n_c p_c (1 - p_c), p_c a class's logit probability of suburb 1 at pi*,
  // here from the paper's utilities by hand.
  double variance = 0.0;
  for (const choice::DriverClass& c : test_support::paper_classes()) {
    const double u1 = c.incentive_weight[0] * op.incentive[0] + c.attribute_utility[0];
    const double u2 = c.incentive_weight[1] * op.incentive[1] + c.attribute_utility[1];
    const double city = c.city_bias + c.attribute_utility[2];
    const double p1 = std::exp(u1) / (std::exp(u1) + std::exp(u2) + std::exp(city));
    variance += static_cast<double>(c.count) * p1 * (1.0 - p1);
  }
  EXPECT_NEAR(op.binomial_floor()[0], std::sqrt(variance), 1e-9);
  // Two classes of different tastes spread less than 100 alike drivers with the same mean, 25 of 100.
  EXPECT_LT(op.binomial_floor()[0], std::sqrt(100.0 * 0.25 * 0.75));
}

TEST(OperatingPoint, NamesReferencesTheLimitsCannotReach) {
  const choice::Population p = paper_population();
  const std::vector<double> r{25.0, 35.0};
  const std::vector<std::optional<control::Limits>> limits{control::Limits{0.0, 8.0}, control::Limits{0.0, 1.0}};
  const OperatingPoint op = operating_point(p, r, limits);
  ASSERT_EQ(op.unreachable, std::vector<std::size_t>{1});
  EXPECT_DOUBLE_EQ(op.incentive[1], 1.0);
  EXPECT_NEAR(op.response.expected(0), 25.0, 1e-6);  // suburb 1 still meets its own
  // Without limits a reference of every driver is unreachable too.
  const std::vector<double> all{100.0, 0.0};
  EXPECT_FALSE(operating_point(p, all, kNoLimits).unreachable.empty());
}

std::vector<loop::SuburbControl> one_suburb(const control::StateSpace& c, double reference = 0.0) {
  return {loop::SuburbControl{reference, control::Controller(c), control::delay(1)}};
}

TEST(ClosedLoop, IntegratorBehindADelayMatchesTheClosedForm) {
  // pi[k] = pi[k-1] + ki e[k], e[k] = -y[k-1], y = J pi + w: u = J pi obeys u' = (1 - g) u - g w, so the
  // poles are {0, 1 - g} and var(y) = var(w) * 2 / (2 - g).
  const double J = 200.0, g = 0.5, sigma2 = 16.0;
  const LoopAnalysis a = analyse(one_suburb(control::pi_controller(0.0, g / J)), Eigen::MatrixXd::Constant(1, 1, J),
                                 Eigen::MatrixXd::Constant(1, 1, sigma2));
  ASSERT_TRUE(a.stable);
  EXPECT_NEAR(a.spectral_radius, 1.0 - g, 1e-9);
  EXPECT_NEAR(a.error_std[0], std::sqrt(sigma2 * 2.0 / (2.0 - g)), 1e-9);
  EXPECT_NEAR(a.occupancy_std[0], a.error_std[0], 1e-9);  // behind a delay, e is y shifted
  EXPECT_NEAR(a.spread_ratio(), std::sqrt(2.0 / (2.0 - g)), 1e-9);
  EXPECT_EQ(*a.settling_steps, settling_steps(0.5));
  EXPECT_EQ(settling_steps(0.5), 6U);  // 0.5^6 = 1.6 % < 2 % < 0.5^5
}

TEST(ClosedLoop, LagControllerPolesSolveTheCharacteristicEquation) {
  // z^2 + (g - beta) z - g alpha = 0 for C = kappa (z - alpha) / (z - beta) behind a one-step delay.
  const double J = 100.0, alpha = -0.2, beta = 0.9, kappa = 0.004;
  const double g = kappa * J;
  const LoopAnalysis a = analyse(one_suburb(control::lag_controller(alpha, beta, kappa)),
                                 Eigen::MatrixXd::Constant(1, 1, J), Eigen::MatrixXd::Constant(1, 1, 1.0));
  for (const std::complex<double>& z : a.poles) EXPECT_LT(std::abs(z * z + (g - beta) * z - g * alpha), 1e-9);
}

TEST(ClosedLoop, ThePapersGainsAreUnstableAndHerd) {
  const choice::Population p = paper_population();
  const std::vector<double> r{25.0, 35.0};
  const OperatingPoint op = operating_point(p, r, kNoLimits);
  std::vector<loop::SuburbControl> paper{
      {25.0, control::Controller(control::lag_controller(-0.01, 0.9, 0.15)), control::delay(1)},
      {35.0, control::Controller(control::lag_controller(-0.01, 0.99, 0.2)), control::delay(1)}};
  const LoopAnalysis a = analyse(paper, op.jacobian(), op.covariance());
  EXPECT_FALSE(a.stable);
  EXPECT_GT(a.spectral_radius, 10.0);  // loop gain kappa J ~ 26
  // The mean-field loop does not settle: it swings by most of the population.
  for (double s : mean_field_swing(loop::FeedbackLoop(paper), p)) EXPECT_GT(s, 20.0);
  // Low gains with the operating point as feedforward: no swing at all.
  std::vector<loop::SuburbControl> gentle;
  for (std::size_t j = 0; j < 2; ++j)
    gentle.push_back({r[j], control::Controller(control::lag_controller(0.0, 0.98, 0.002), std::nullopt, op.incentive[j]),
                      control::delay(1)});
  EXPECT_TRUE(analyse(gentle, op.jacobian(), op.covariance()).stable);
  for (double s : mean_field_swing(loop::FeedbackLoop(gentle), p)) EXPECT_LT(s, 0.01);
}

}  // namespace
}  // namespace ergopark::design
