// The logit's response: expected occupancy, its Jacobian (against central differences) and the
// covariance of independent multinomial draws (against the formula by hand).
#include "choice/response.hpp"
#include "choice/logit.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace ergopark::choice {
namespace {

Population paper_population() {
  random::Rng unused = random::make_rng(0, 0);
  const auto classes = test_support::paper_classes();
  return Population(classes, unused);
}

TEST(Response, ExpectedOccupancyCountsEveryDriver) {
  const Population p = paper_population();
  const std::vector<double> pi{5.0, 6.0};
  const Response r = response(p, pi);
  EXPECT_NEAR(r.expected.sum(), 100.0, 1e-9);
  EXPECT_NEAR(r.class_expected.row(0).sum(), 20.0, 1e-9);
  EXPECT_NEAR(r.class_expected.row(1).sum(), 80.0, 1e-9);
}

TEST(Response, JacobianMatchesCentralDifferences) {
  const Population p = paper_population();
  const std::vector<double> pi{5.1, 6.0, 0.5};  // the incentives, then the City's fee change
  const Response r = response(p, pi);
  constexpr double h = 1e-6;
  for (std::size_t m = 0; m < 3; ++m) {
    std::vector<double> up = pi, down = pi;
    up[m] += h;
    down[m] -= h;
    const Eigen::VectorXd d = (response(p, up).expected - response(p, down).expected) / (2 * h);
    for (Eigen::Index l = 0; l < 3; ++l)
      EXPECT_NEAR(r.jacobian(l, static_cast<Eigen::Index>(m)), d(l), 1e-5 * std::max(1.0, std::abs(d(l))));
  }
  // Substitutes: a suburb's incentive draws drivers from every other location.
  EXPECT_GT(r.jacobian(0, 0), 0.0);
  EXPECT_LT(r.jacobian(1, 0), 0.0);
  EXPECT_LT(r.jacobian(2, 0), 0.0);
  // A City fee (weight: minus the incentive weight by default) sends drivers to the suburbs.
  EXPECT_LT(r.jacobian(2, 2), 0.0);
  EXPECT_GT(r.jacobian(0, 2), 0.0);
}

TEST(Response, CovarianceIsTheSumOfMultinomialCovariances) {
  const Population p = paper_population();
  const std::vector<double> pi{5.0, 6.0};
  const Response r = response(p, pi);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 3);
  const auto classes = test_support::paper_classes();
  for (const auto& c : classes) {
    std::vector<double> u(3);
    for (std::size_t l = 0; l < 3; ++l) u[l] = c.attribute_utility[l] + (l < 2 ? c.incentive_weight[l] * pi[l] : c.city_bias);
    logit_probabilities(u, u);
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b)
        expected(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) +=
            static_cast<double>(c.count) * u[a] * ((a == b ? 1.0 : 0.0) - u[b]);
  }
  EXPECT_LT((r.covariance - expected).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace ergopark::choice
