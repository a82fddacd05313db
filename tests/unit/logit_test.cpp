// Multinomial logit probabilities and log-sum-exp (choice/logit.hpp).
#include "choice/logit.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace {

using ergopark::choice::log_sum_exp;
using ergopark::choice::logit_probabilities;

// The paper's Fig. 3 driver: gamma_10 = gamma_20 = 10, sum gamma_1k X_1k = -62.28, sum gamma_2k X_2k = -66,
// bias = 35 and sum gamma_Ck X_Ck = -53.12, so U = (10 pi_1 - 62.28, 10 pi_2 - 66, 35 - 53.12). That the
// model computes these utilities is population_test's (DriverUtilitiesFollowTheModel).
std::array<double, 3> fig3_utilities(double pi1, double pi2) {
  return {10.0 * pi1 - 62.28, 10.0 * pi2 - 66.0, 35.0 - 53.12};
}

// p_l = exp(U_l) / sum_m exp(U_m) straight from the formula, with no shift: fine for the moderate
// utilities of Fig. 3 (|U| < 100), and independent of the implementation's log-sum-exp.
std::array<double, 3> logit_by_hand(const std::array<double, 3>& u) {
  const double e0 = std::exp(u[0]);
  const double e1 = std::exp(u[1]);
  const double e2 = std::exp(u[2]);
  const double sum = e0 + e1 + e2;
  return {e0 / sum, e1 / sum, e2 / sum};
}

std::array<double, 3> logit(const std::array<double, 3>& u) {
  std::array<double, 3> p{};
  logit_probabilities(u, p);
  return p;
}

// Relative comparison: Fig. 3's probabilities span 1e-25 .. 1, so an absolute tolerance would say nothing
// about the small ones.
void expect_relative(double got, double expected, double tolerance) {
  EXPECT_LE(std::abs(got - expected), tolerance * std::abs(expected)) << "got " << got << ", expected " << expected;
}

TEST(Logit, Fig3ProbabilitiesMatchTheFormula) {
  const std::vector<std::array<double, 2>> points = {{0.0, 0.0}, {4.5, 5.5}, {5.0, 5.0}, {2.0, 8.0},
                                                     {8.0, 2.0}, {10.0, 10.0}, {4.4, 4.8}};
  for (const auto& [pi1, pi2] : points) {
    SCOPED_TRACE(testing::Message() << "pi = (" << pi1 << ", " << pi2 << ")");
    const auto u = fig3_utilities(pi1, pi2);
    const auto expected = logit_by_hand(u);
    const auto got = logit(u);
    for (std::size_t l = 0; l < 3; ++l) expect_relative(got[l], expected[l], 1e-12);
  }
}

TEST(Logit, Fig3ProbabilitiesAgainstWrittenValues) {
  // Evaluated once from the formula (double precision, Python's math.exp); written here so the test does not
  // only compare the implementation with the same formula typed again.
  const auto at_zero = logit(fig3_utilities(0.0, 0.0));
  expect_relative(at_zero[0], 6.6306435104068998e-20, 1e-10);  // exp(-44.16) / (1 + ...)
  expect_relative(at_zero[1], 1.6068680162744146e-21, 1e-10);  // exp(-47.88) / (1 + ...)
  EXPECT_DOUBLE_EQ(at_zero[2], 1.0);

  const auto mid = logit(fig3_utilities(4.5, 5.5));
  expect_relative(mid[0], 0.001868389261556678, 1e-10);
  expect_relative(mid[1], 0.99732500743236741, 1e-10);
  expect_relative(mid[2], 0.00080660330607590543, 1e-10);

  const auto even = logit(fig3_utilities(5.0, 5.0));
  expect_relative(even[0], 0.97357445313856217, 1e-10);
  expect_relative(even[1], 0.023593571992746257, 1e-10);
  expect_relative(even[2], 0.0028319748686916257, 1e-10);
}

TEST(Logit, IncentivesMoveDriversAsFig3Shows) {
  // For fixed pi_2, more pi_1 makes Suburb 1 more likely and the City less likely (strictly, up to pi_1 = 6,
  // beyond which p_1 rounds to 1 in double precision).
  double previous_suburb1 = 0.0, previous_city = 2.0;
  for (double pi1 = 0.0; pi1 <= 6.0; pi1 += 0.5) {
    const auto p = logit(fig3_utilities(pi1, 3.0));
    EXPECT_GT(p[0], previous_suburb1);
    if (pi1 >= 3.0) {
      EXPECT_LT(p[2], previous_city);  // below pi_1 = 3, p_City rounds to 1
    } else {
      EXPECT_LE(p[2], previous_city);
    }
    previous_suburb1 = p[0];
    previous_city = p[2];
  }
}

TEST(Logit, ProbabilitiesSumToOne) {
  for (double pi1 = 0.0; pi1 <= 10.0; pi1 += 0.25)
    for (double pi2 = 0.0; pi2 <= 10.0; pi2 += 0.25) {
      const auto p = logit(fig3_utilities(pi1, pi2));
      EXPECT_NEAR(p[0] + p[1] + p[2], 1.0, 1e-15) << pi1 << ", " << pi2;
      for (double v : p) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
      }
    }
}

TEST(Logit, StableForUtilitiesOfOrderOneMillion) {
  // exp(1e6) overflows and exp(-1e6) underflows: the naive formula gives inf/inf or 0/0 = NaN here.
  const auto expect_probabilities = [](const std::vector<double>& u, const std::vector<double>& expected) {
    std::vector<double> p(u.size());
    logit_probabilities(u, p);
    double sum = 0.0;
    for (std::size_t l = 0; l < u.size(); ++l) {
      EXPECT_TRUE(std::isfinite(p[l])) << l;
      EXPECT_NEAR(p[l], expected[l], 1e-15) << l;
      sum += p[l];
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
  };
  expect_probabilities({1e6, 0.0, -1e6}, {1.0, 0.0, 0.0});
  expect_probabilities({-1e6, 1e6, 0.0}, {0.0, 1.0, 0.0});
  expect_probabilities({-1e6, -1e6 + 1.0, 1e6}, {0.0, 0.0, 1.0});
  expect_probabilities({1e6, 1e6, -1e6}, {0.5, 0.5, 0.0});
  expect_probabilities({-1e6, -1e6, -1e6}, {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0});
  const double e = std::exp(-1.0);
  expect_probabilities({1e6, 1e6 - 1.0, 0.0}, {1.0 / (1.0 + e), e / (1.0 + e), 0.0});

  // The lag loops can wind incentives up to 1e5: utilities of 1e6 in Fig. 3's model.
  const auto far = logit(fig3_utilities(1e5, 0.0));
  EXPECT_EQ(far[0], 1.0);
  EXPECT_EQ(far[1], 0.0);
  EXPECT_EQ(far[2], 0.0);
  const auto negative = logit(fig3_utilities(-1e5, -1e5));
  EXPECT_EQ(negative[2], 1.0);
  EXPECT_EQ(negative[0] + negative[1], 0.0);
}

TEST(Logit, InPlaceCallGivesTheSameProbabilities) {
  // commands.cpp overwrites utilities with probabilities through the same span.
  const auto u = fig3_utilities(4.5, 5.5);
  const auto expected = logit(u);
  std::array<double, 3> in_place = u;
  logit_probabilities(in_place, in_place);
  for (std::size_t l = 0; l < 3; ++l) EXPECT_DOUBLE_EQ(in_place[l], expected[l]);
}

TEST(Logit, SingleAlternativeIsCertain) {
  std::array<double, 1> u{-123.0}, p{};
  logit_probabilities(u, p);
  EXPECT_EQ(p[0], 1.0);
}

TEST(LogSumExp, SmallValuesMatchTheFormula) {
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{0.0}), 0.0);
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{0.0, 0.0, 0.0}), std::log(3.0));
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{1.0, 2.0, 3.0}),
                   std::log(std::exp(1.0) + std::exp(2.0) + std::exp(3.0)));
  const auto u = fig3_utilities(4.5, 5.5);
  EXPECT_NEAR(log_sum_exp(u), std::log(std::exp(u[0]) + std::exp(u[1]) + std::exp(u[2])), 1e-13);
}

TEST(LogSumExp, LargeValuesStayFinite) {
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{1e6, 1e6}), 1e6 + std::log(2.0));
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{-1e6, -1e6, -1e6}), -1e6 + std::log(3.0));
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{1e6, -1e6}), 1e6);
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{710.0, 0.0}), 710.0);  // exp(710) overflows a double
  EXPECT_DOUBLE_EQ(log_sum_exp(std::vector<double>{-800.0}), -800.0);     // exp(-800) underflows to 0
}

TEST(LogSumExp, IsTheNormaliserOfTheProbabilities) {
  const auto u = fig3_utilities(5.0, 5.0);
  const double lse = log_sum_exp(u);
  const auto p = logit(u);
  for (std::size_t l = 0; l < 3; ++l) expect_relative(p[l], std::exp(u[l] - lse), 1e-13);
}

}  // namespace
