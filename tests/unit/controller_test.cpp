// Controllers with optional incentive limits and anti-windup (control/controller.hpp).
#include "control/controller.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using ergopark::control::Controller;
using ergopark::control::delay;
using ergopark::control::lag_controller;
using ergopark::control::Limits;
using ergopark::control::moving_average;
using ergopark::control::pi_controller;
using ergopark::control::StateSpace;
using ergopark::test_support::lag_by_hand;

// Runs a controller on an error sequence from the zero state.
std::vector<double> run(const Controller& controller, const std::vector<double>& errors) {
  std::vector<double> x(controller.nstates(), 0.0), x_next(controller.nstates(), 0.0), out;
  for (double e : errors) {
    out.push_back(controller.step(x, e, x_next));
    std::swap(x, x_next);
  }
  return out;
}

std::vector<double> errors_with_sign_change(std::size_t positive, double high, std::size_t negative, double low) {
  std::vector<double> e(positive, high);
  e.insert(e.end(), negative, low);
  return e;
}

constexpr double kAlpha = -0.01, kBeta = 0.9, kKappa = 0.15;  // the paper's C_1

TEST(Controller, UnlimitedIsTheLagDifferenceEquation) {
  const Controller controller(lag_controller(kAlpha, kBeta, kKappa));
  EXPECT_FALSE(controller.limits().has_value());
  EXPECT_EQ(controller.nstates(), 1U);
  std::vector<double> e;
  for (int k = 0; k < 100; ++k) e.push_back(std::cos(0.3 * k) * 10.0 - 2.0);
  const auto got = run(controller, e);
  const auto expected = lag_by_hand(kAlpha, kBeta, kKappa, e);
  for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(got[k], expected[k], 1e-12) << k;
}

TEST(Controller, LimitsThatAreNeverReachedChangeNothing) {
  const Controller free(lag_controller(kAlpha, kBeta, kKappa));
  const Controller wide(lag_controller(kAlpha, kBeta, kKappa), Limits{-1e6, 1e6});
  std::vector<double> e;
  for (int k = 0; k < 100; ++k) e.push_back(std::sin(0.2 * k) * 20.0);
  EXPECT_EQ(run(free, e), run(wide, e));
}

TEST(Controller, OutputIsClampedToTheLimits) {
  const Controller limited(lag_controller(kAlpha, kBeta, kKappa), Limits{-0.5, 2.0});
  std::vector<double> e;
  for (int k = 0; k < 300; ++k) e.push_back(std::sin(0.05 * k) * 30.0);
  const auto pi = run(limited, e);
  bool hit_max = false, hit_min = false;
  for (double p : pi) {
    EXPECT_GE(p, -0.5);
    EXPECT_LE(p, 2.0);
    hit_max = hit_max || p == 2.0;
    hit_min = hit_min || p == -0.5;
  }
  EXPECT_TRUE(hit_max);
  EXPECT_TRUE(hit_min);
}

TEST(Controller, AntiWindupLeavesTheUpperLimitAsSoonAsTheErrorChangesSign) {
  // 300 steps of error +10 drive the unlimited lag towards its DC value 1.515 * 10 = 15.15, far above the
  // limit 2. Then the error turns to -1.
  const std::size_t saturated = 300;
  const auto e = errors_with_sign_change(saturated, 10.0, 200, -1.0);
  const Limits limits{0.0, 2.0};
  const auto with_anti_windup = run(Controller(lag_controller(kAlpha, kBeta, kKappa), limits), e);
  const auto unlimited = run(Controller(lag_controller(kAlpha, kBeta, kKappa)), e);

  for (std::size_t k = 10; k < saturated; ++k) ASSERT_EQ(with_anti_windup[k], 2.0) << k;
  // Leaves the limit at the first step with a negative error...
  EXPECT_LT(with_anti_windup[saturated], 2.0);
  EXPECT_GT(with_anti_windup[saturated], 0.0);
  // ... while clamping the unlimited controller's output (a limit without anti-windup) stays at the limit
  // until its wound-up state has decayed.
  std::size_t naive_stays = 0;
  for (std::size_t k = saturated; k < e.size() && std::clamp(unlimited[k], limits.min, limits.max) == limits.max; ++k)
    ++naive_stays;
  EXPECT_GT(naive_stays, 10U);
  // Both end at the same place: -1 * DC gain = -1.515, clamped to 0.
  EXPECT_NEAR(with_anti_windup.back(), 0.0, 1e-12);
}

TEST(Controller, AntiWindupLeavesTheLowerLimitAsSoonAsTheErrorChangesSign) {
  const std::size_t saturated = 300;
  const auto e = errors_with_sign_change(saturated, -10.0, 200, 1.0);
  const auto pi = run(Controller(lag_controller(kAlpha, kBeta, kKappa), Limits{-1.0, 5.0}), e);
  EXPECT_EQ(pi[saturated - 1], -1.0);
  EXPECT_GT(pi[saturated], -1.0);
  // Converges to the unlimited steady state 1.515, inside the limits.
  EXPECT_NEAR(pi.back(), 1.515, 1e-3);
}

TEST(Controller, AntiWindupStateIsConsistentWithTheOfferedIncentive) {
  // Hanus conditioning: in saturation the state advances with the error e_c that would have produced the
  // limit, so the limited controller is exactly the unlimited one driven by that e_c sequence.
  const auto e = errors_with_sign_change(80, 10.0, 40, -3.0);
  const Controller limited(lag_controller(kAlpha, kBeta, kKappa), Limits{0.0, 2.0});
  const auto pi = run(limited, e);
  // Recover e_c from the offered incentives: pi[k] = kappa (beta - alpha) x[k] + kappa e_c[k], where
  // x[k+1] = beta x[k] + e_c[k].
  double x = 0.0;
  std::vector<double> conditioned;
  for (double p : pi) {
    const double ec = (p - kKappa * (kBeta - kAlpha) * x) / kKappa;
    conditioned.push_back(ec);
    x = kBeta * x + ec;
  }
  const auto replay = lag_by_hand(kAlpha, kBeta, kKappa, conditioned);
  for (std::size_t k = 0; k < pi.size(); ++k) EXPECT_NEAR(replay[k], pi[k], 1e-9) << k;
  // Unsaturated steps use the real error.
  for (std::size_t k = 0; k < pi.size(); ++k)
    if (pi[k] > 0.0 && pi[k] < 2.0) {
      EXPECT_NEAR(conditioned[k], e[k], 1e-9) << k;
    }
}

TEST(Controller, EqualLimitsPinTheOutput) {
  const auto pi = run(Controller(pi_controller(0.5, 0.1), Limits{3.0, 3.0}), errors_with_sign_change(20, 4.0, 20, -4.0));
  for (double p : pi) EXPECT_EQ(p, 3.0);
}

TEST(Controller, ConstantIgnoresTheError) {
  const Controller fixed = Controller::constant(3.25);
  EXPECT_EQ(fixed.nstates(), 0U);
  EXPECT_FALSE(fixed.limits().has_value());
  std::vector<double> x, x_next;
  for (double e : {-100.0, 0.0, 7.0, 1e6}) EXPECT_EQ(fixed.step(x, e, x_next), 3.25) << e;
}

TEST(Controller, OffsetIsAddedToTheSystemsOutput) {
  std::vector<double> e;
  for (int k = 0; k < 50; ++k) e.push_back(std::sin(0.4 * k) * 5.0);
  const auto plain = run(Controller(lag_controller(kAlpha, kBeta, kKappa)), e);
  const auto shifted = run(Controller(lag_controller(kAlpha, kBeta, kKappa), std::nullopt, 1.5), e);
  for (std::size_t k = 0; k < e.size(); ++k) EXPECT_NEAR(shifted[k], plain[k] + 1.5, 1e-12) << k;
  // With limits the offset counts towards the limit: equal to the shifted output until it first leaves
  // [0, 2] (after which anti-windup changes the state), at the limit then, and within it always.
  const auto limited = run(Controller(lag_controller(kAlpha, kBeta, kKappa), Limits{0.0, 2.0}, 1.5), e);
  std::size_t k = 0;
  for (; k < e.size() && shifted[k] >= 0.0 && shifted[k] <= 2.0; ++k) EXPECT_NEAR(limited[k], shifted[k], 1e-12) << k;
  ASSERT_LT(k, e.size()) << "the test needs the shifted output to leave [0, 2]";
  EXPECT_EQ(limited[k], shifted[k] > 2.0 ? 2.0 : 0.0);
  for (double p : limited) {
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 2.0);
  }
}

TEST(Controller, RejectsBadLimits) {
  EXPECT_THROW(Controller(lag_controller(kAlpha, kBeta, kKappa), Limits{2.0, 1.0}), std::invalid_argument);
  // Strictly proper systems (D = 0) cannot be conditioned through their current input.
  EXPECT_THROW(Controller(delay(1), Limits{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Controller(moving_average(3), Limits{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Controller(lag_controller(kAlpha, kBeta, 0.0), Limits{0.0, 1.0}), std::invalid_argument);
  // Without limits they are fine.
  EXPECT_NO_THROW(Controller(delay(1)));
  EXPECT_NO_THROW(Controller(pi_controller(0.5, 0.1), Limits{0.0, 10.0}));
}

}  // namespace
