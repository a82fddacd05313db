// ergopark estimate's mixed logit on Swissmetro (Biogeme's b05normal_mixture): the adaptive quadrature
// against a high-order reference, and the integrated estimate at the exact integral's optimum. Label
// `estimation`: about 25 s in a release build, minutes in a debug one.
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/mixed_logit.hpp"
#include "estimate/model.hpp"
#include "unit/estimate_testing.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ergopark::estimate {
namespace {

using test_support::find;
using test_support::kSwissmetro;

const std::string kMixtureModel = ERGOPARK_SOURCE_DIR "/scenarios/estimation/swissmetro-normal-mixture.yaml";

// The mixed logit's adaptive quadrature against a brute-force reference: the trapezoid rule on
// z in [-12, 12] with 6001 points, exponentially accurate for this smooth, Gaussian-weighted integrand.
TEST(SwissmetroMixture, QuadratureMatchesAHighOrderReference) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kMixtureModel);
  const Design d = make_design(m, read_table(kSwissmetro));
  const MixedLikelihood f(m, d, m.integration, 2);
  Eigen::VectorXd theta(6);  // ASC_CAR, ASC_TRAIN, ASC_SM, B_TIME, B_TIME_S, B_COST
  theta << 0.1, -0.4, 0.0, -2.2, 1.6, -1.3;
  const double ll = f.evaluate(theta, Need::value_and_gradient).value;
  const LogitLikelihood logit(d);
  double reference = 0.0;
  constexpr int kPoints = 6001;
  const double h = 24.0 / (kPoints - 1);
  std::vector<double> p(d.observations(), 0.0);
  for (int q = 0; q < kPoints; ++q) {
    const double z = -12.0 + h * q, w = h * std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    Eigen::VectorXd at = theta;
    at(3) = theta(3) + theta(4) * z;
    at(4) = 0.0;
    const Eigen::MatrixXd probabilities = logit.probabilities(at);
    for (std::size_t n = 0; n < d.observations(); ++n) p[n] += w * probabilities(static_cast<Eigen::Index>(n), d.chosen[n]);
  }
  for (double v : p) reference += std::log(v);
  EXPECT_NEAR(ll, reference, 1e-6);
  // Adaptive: more boxes than the 4 it starts from where the integrand needs them.
  std::size_t most = 0;
  for (std::size_t i = 0; i < 50; ++i) most = std::max(most, f.quadrature_boxes(theta, i));
  EXPECT_GT(most, 4u);
  // The analytic gradient against central differences of the quadrature's log-likelihood.
  const Eigen::VectorXd g = f.evaluate(theta, Need::value_and_gradient).gradient;
  for (Eigen::Index k : {0, 3, 4, 5}) {
    Eigen::VectorXd up = theta, down = theta;
    up(k) += 1e-5;
    down(k) -= 1e-5;
    const double numeric = (f.evaluate(up, Need::value_and_gradient).value - f.evaluate(down, Need::value_and_gradient).value) / 2e-5;
    EXPECT_NEAR(g(k), numeric, 1e-4 * std::max(1.0, std::abs(numeric))) << k;
  }
}

// Biogeme's b05normal_mixture by integration. The quadrature is exact to 1e-10 per observation, so its
// optimum is the exact integral's; checked here by the reference rule's gradient at it being ~0.
TEST(SwissmetroMixture, IntegratedEstimate) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kMixtureModel);
  const Design d = make_design(m, read_table(kSwissmetro));
  const Results r = estimate(m, d, {2, ""});
  EXPECT_TRUE(r.fit.optimiser.converged) << r.fit.optimiser.message;
  // Far above the logit's -5331.252: the spread of the time coefficient is well determined.
  EXPECT_GT(r.final_log_likelihood, -5331.252 + 50.0);
  EXPECT_GT(std::abs(find(r.fit, "B_TIME_S").value), 5.0 * find(r.fit, "B_TIME_S").robust_std_err);
  Integration tight = m.integration;
  tight.tolerance = 1e-13;
  const MixedLikelihood reference(m, d, tight, 2);
  const Evaluation at = reference.evaluate(r.fit.optimiser.theta, Need::value_and_gradient);
  EXPECT_NEAR(at.value, r.final_log_likelihood, 1e-6);
  // A gradient this small moves the log-likelihood by far less than 0.01 at the true optimum.
  EXPECT_LT(at.gradient.cwiseAbs().maxCoeff(), 0.05);
}

}  // namespace
}  // namespace ergopark::estimate
