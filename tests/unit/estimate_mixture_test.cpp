// ergopark estimate's mixed logit on Swissmetro (Biogeme's b05normal_mixture): the adaptive quadrature
// against a high-order reference, the integrated estimate at the exact integral's optimum, and the MLHS
// estimate near it. Label
// `estimation`: about 25 s in a release build, minutes in a debug one.
#include "estimate/data_table.hpp"
#include "estimate/estimation.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/mixed_logit.hpp"
#include "estimate/model.hpp"
#include "estimate_reference.hpp"
#include "unit/estimate_testing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace ergopark::estimate {
namespace {

using test_support::find;
using test_support::kSwissmetro;

const std::string kMixtureModel = ERGOPARK_SOURCE_DIR "/scenarios/estimation/swissmetro-normal-mixture.yaml";

// The reference at theta by the trapezoid rule on z in [-12, 12] with 6001 points, exponentially
// accurate for this smooth, Gaussian-weighted integrand.
Reference trapezoid_reference(const Design& d, const Eigen::VectorXd& theta) {
  std::vector<std::pair<double, Eigen::VectorXd>> points;
  constexpr int kPoints = 6001;
  const double h = 24.0 / (kPoints - 1);
  for (int q = 0; q < kPoints; ++q) {
    const double z = -12.0 + h * q;
    Eigen::VectorXd at = theta;
    at(3) = theta(3) + theta(4) * z;
    at(4) = 0.0;
    points.emplace_back(h * std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI), at);
  }
  return reference_integral(d, points);
}

// The mixed logit's adaptive quadrature against the brute-force reference.
TEST(SwissmetroMixture, QuadratureMatchesAHighOrderReference) {
  REQUIRE_SWISSMETRO();
  const ModelSpec m = read_model(kMixtureModel);
  const Design d = make_design(m, read_table(kSwissmetro));
  const MixedLikelihood f(m, d, m.integration, 2);
  Eigen::VectorXd theta(6);  // ASC_CAR, ASC_TRAIN, ASC_SM, B_TIME, B_TIME_S, B_COST
  theta << 0.1, -0.4, 0.0, -2.2, 1.6, -1.3;
  const double ll = f.evaluate(theta, Need::value_and_gradient).value;
  EXPECT_NEAR(ll, trapezoid_reference(d, theta).log_likelihood, 1e-6);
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

// MLHS with 2,000 draws. At the integral's optimum (IntegratedEstimate's, rounded), over 8 seeds: the
// simulated log-likelihood's mean is the reference's within 3 standard errors of that mean plus the bias
// sd^2 / 2 (Jensen's, for an unbiased P_i of variance sd^2 in log-likelihood units); and sd is a tenth of
// independent draws' at most (the strata's variance reduction: about 0.86 for independent draws here).
// The maximum by seed 1 is the integral's (-5214.893) within 4 sd (the noise moves it only to second
// order; 4 for sd's own error from 8 seeds).
TEST(SwissmetroMixture, MlhsMatchesTheIntegral) {
  REQUIRE_SWISSMETRO();
  ModelSpec m = read_model(kMixtureModel);
  const Design d = make_design(m, read_table(kSwissmetro));
  Eigen::VectorXd optimum(6);
  optimum << 0.137, -0.402, 0.0, -2.260, 1.658, -1.286;
  const Reference reference = trapezoid_reference(d, optimum);
  constexpr std::size_t kDraws = 2000, kSeeds = 8;
  std::vector<double> ll;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const MixedLikelihood f(m, d, {IntegrationMethod::simulation, 1e-10, kDraws, seed, Sequence::mlhs}, 2);
    ll.push_back(f.evaluate(optimum, Need::value_and_gradient).value);
  }
  const double mean = std::accumulate(ll.begin(), ll.end(), 0.0) / kSeeds;
  double squares = 0.0;
  for (double v : ll) squares += (v - mean) * (v - mean);
  const double sd = std::sqrt(squares / (kSeeds - 1));
  RecordProperty("simulation_sd", std::to_string(sd));
  EXPECT_NEAR(mean, reference.log_likelihood, 3.0 * sd / std::sqrt(double(kSeeds)) + 0.5 * sd * sd) << "sd " << sd;
  EXPECT_LT(sd, 0.1 * std::sqrt(reference.simulation_variance / kDraws));
  m.integration = {IntegrationMethod::simulation, 1e-10, kDraws, 1, Sequence::mlhs};
  const Results r = estimate(m, d, {2, ""});
  EXPECT_TRUE(r.fit.optimiser.converged) << r.fit.optimiser.message;
  EXPECT_NEAR(r.final_log_likelihood, -5214.893, 4.0 * sd) << "sd " << sd;
}

}  // namespace
}  // namespace ergopark::estimate
