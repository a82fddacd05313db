// Discrete LTI systems, the lag / PI controllers and the filters (control/state_space.hpp).
#include "control/state_space.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using ergopark::control::delay;
using ergopark::control::lag_controller;
using ergopark::control::moving_average;
using ergopark::control::pi_controller;
using ergopark::control::StateSpace;
using ergopark::test_support::lag_by_hand;

// y[k] through the Eigen forms output(x, u) / next_state(x, u), from x[0] = 0.
std::vector<double> simulate_eigen(const StateSpace& system, const std::vector<double>& u) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(system.nstates()));
  std::vector<double> y;
  for (double uk : u) {
    y.push_back(system.output(x, uk));
    x = system.next_state(x, uk);
  }
  return y;
}

// The same through the span hot path, with two alternating buffers.
std::vector<double> simulate_span(const StateSpace& system, const std::vector<double>& u) {
  std::vector<double> x(system.nstates(), 0.0), x_next(system.nstates(), 0.0);
  std::vector<double> y;
  for (double uk : u) {
    y.push_back(system.output(std::span<const double>(x), uk));
    system.next_state(x, uk, x_next);
    std::swap(x, x_next);
  }
  return y;
}

std::vector<double> impulse(std::size_t n) {
  std::vector<double> u(n, 0.0);
  u[0] = 1.0;
  return u;
}

std::vector<double> step_input(std::size_t n) { return std::vector<double>(n, 1.0); }

// An input that exercises everything: irregular, sign-changing.
std::vector<double> wiggle(std::size_t n) {
  std::vector<double> u;
  for (std::size_t k = 0; k < n; ++k) u.push_back(3.0 * std::sin(0.7 * static_cast<double>(k)) + 0.25 * static_cast<double>(k % 5));
  return u;
}

void expect_sequences_near(const std::vector<double>& got, const std::vector<double>& expected, double tolerance) {
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k)
    ASSERT_NEAR(got[k], expected[k], tolerance * std::max(1.0, std::abs(expected[k]))) << "step " << k;
}

struct LagParameters {
  double alpha, beta, kappa;
};

// The paper's two controllers, and one with a negative pole and a zero on the other side.
const std::vector<LagParameters> kLags = {{-0.01, 0.9, 0.15}, {-0.01, 0.99, 0.2}, {0.5, -0.7, 2.0}};

TEST(LagController, ImpulseStepAndArbitraryResponsesFollowTheDifferenceEquation) {
  for (const auto& [alpha, beta, kappa] : kLags) {
    SCOPED_TRACE(testing::Message() << "alpha " << alpha << ", beta " << beta << ", kappa " << kappa);
    const StateSpace lag = lag_controller(alpha, beta, kappa);
    for (const auto& input : {impulse(200), step_input(200), wiggle(200)}) {
      const auto expected = lag_by_hand(alpha, beta, kappa, input);
      expect_sequences_near(simulate_eigen(lag, input), expected, 1e-12);
      expect_sequences_near(simulate_span(lag, input), expected, 1e-12);
    }
  }
}

TEST(LagController, ImpulseResponseClosedForm) {
  // C(z) = kappa (z - alpha) / (z - beta): h[0] = kappa, h[k] = kappa (beta - alpha) beta^(k-1) for k >= 1.
  const double alpha = -0.01, beta = 0.9, kappa = 0.15;
  const auto h = simulate_span(lag_controller(alpha, beta, kappa), impulse(60));
  EXPECT_NEAR(h[0], kappa, 1e-15);
  for (std::size_t k = 1; k < h.size(); ++k)
    EXPECT_NEAR(h[k], kappa * (beta - alpha) * std::pow(beta, static_cast<double>(k - 1)), 1e-14) << k;
}

TEST(LagController, StepResponseSettlesAtTheDcGain) {
  for (const auto& [alpha, beta, kappa] : kLags) {
    const StateSpace lag = lag_controller(alpha, beta, kappa);
    const double expected = kappa * (1.0 - alpha) / (1.0 - beta);
    EXPECT_NEAR(lag.dcgain(), expected, 1e-12 * std::abs(expected));
    const auto y = simulate_span(lag, step_input(5000));
    EXPECT_NEAR(y.back(), expected, 1e-9 * std::abs(expected)) << "beta " << beta;
  }
  // The paper's C_1: 0.15 * 1.01 / 0.1.
  EXPECT_NEAR(lag_controller(-0.01, 0.9, 0.15).dcgain(), 1.515, 1e-12);
}

TEST(LagController, PoleStabilityAndShape) {
  const StateSpace lag = lag_controller(-0.01, 0.9, 0.15);
  EXPECT_EQ(lag.nstates(), 1U);
  ASSERT_EQ(lag.poles().size(), 1);
  EXPECT_NEAR(lag.poles()(0).real(), 0.9, 1e-15);
  EXPECT_EQ(lag.poles()(0).imag(), 0.0);
  EXPECT_NEAR(lag.spectral_radius(), 0.9, 1e-15);
  EXPECT_TRUE(lag.is_stable());
  EXPECT_FALSE(lag.is_strictly_proper());
  EXPECT_EQ(lag.feedthrough(), 0.15);

  EXPECT_NEAR(lag_controller(0.5, -0.7, 2.0).spectral_radius(), 0.7, 1e-15);  // |pole|, not the pole
  EXPECT_TRUE(lag_controller(0.5, -0.7, 2.0).is_stable());
  EXPECT_FALSE(lag_controller(-0.01, 1.5, 0.15).is_stable());
  EXPECT_FALSE(lag_controller(-0.01, 1.0, 0.15).is_stable());  // on the unit circle: not < 1
  EXPECT_FALSE(lag_controller(-0.01, -1.2, 0.15).is_stable());
}

TEST(PiController, FollowsItsDifferenceEquation) {
  // pi[k] = pi[k-1] + kp (e[k] - e[k-1]) + ki e[k].
  const double kp = 0.5, ki = 0.1;
  const StateSpace pi = pi_controller(kp, ki);
  const auto e = wiggle(150);
  std::vector<double> expected;
  double previous = 0.0, e_previous = 0.0;
  for (double ek : e) {
    previous = previous + kp * (ek - e_previous) + ki * ek;
    e_previous = ek;
    expected.push_back(previous);
  }
  expect_sequences_near(simulate_eigen(pi, e), expected, 1e-12);
  expect_sequences_near(simulate_span(pi, e), expected, 1e-12);
}

TEST(PiController, IntegratorPoleAtOne) {
  const StateSpace pi = pi_controller(0.5, 0.1);
  ASSERT_EQ(pi.poles().size(), 1);
  EXPECT_EQ(pi.poles()(0), std::complex<double>(1.0, 0.0));
  EXPECT_EQ(pi.spectral_radius(), 1.0);
  EXPECT_FALSE(pi.is_stable());
  EXPECT_EQ(pi.dcgain(), std::numeric_limits<double>::infinity());
  // A step error makes the output grow without bound (by ki per step).
  const auto y = simulate_span(pi, step_input(1000));
  EXPECT_NEAR(y.back() - y[y.size() - 2], 0.1, 1e-12);
}

// For a pole at 1 the infinite DC gain takes the sign of the residue C B (D plays no part); for the PI
// controller the residue is ki: with kp = 1, ki = -0.1, C(z) = kp + ki z / (z - 1) -> -inf as z -> 1+.
TEST(PiController, DcGainSignFollowsTheIntegralGain) {
  EXPECT_EQ(pi_controller(1.0, -0.1).dcgain(), -std::numeric_limits<double>::infinity());
}

TEST(Delay, OutputIsTheInputDStepsLate) {
  for (std::size_t d : {1U, 2U, 3U, 7U}) {
    SCOPED_TRACE(testing::Message() << "d = " << d);
    const StateSpace filter = delay(d);
    EXPECT_EQ(filter.nstates(), d);
    EXPECT_TRUE(filter.is_strictly_proper());
    const auto u = wiggle(40);
    std::vector<double> expected;
    for (std::size_t k = 0; k < u.size(); ++k) expected.push_back(k >= d ? u[k - d] : 0.0);
    const auto eigen = simulate_eigen(filter, u);
    const auto span = simulate_span(filter, u);
    for (std::size_t k = 0; k < u.size(); ++k) {
      EXPECT_EQ(eigen[k], expected[k]) << k;
      EXPECT_EQ(span[k], expected[k]) << k;
    }
    const Eigen::VectorXcd poles = filter.poles();
    ASSERT_EQ(poles.size(), static_cast<Eigen::Index>(d));
    for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(std::abs(poles(i)), 1e-6) << "pole " << i;
    EXPECT_TRUE(filter.is_stable());
    EXPECT_NEAR(filter.dcgain(), 1.0, 1e-12);
  }
  EXPECT_THROW(delay(0), std::invalid_argument);
}

std::vector<double> moving_average_by_hand(std::size_t w, const std::vector<double>& u) {
  std::vector<double> y;
  for (std::size_t k = 0; k < u.size(); ++k) {
    double sum = 0.0;
    for (std::size_t i = (k >= w ? k - w : 0); i < k; ++i) sum += u[i];  // u[k-w..k-1]; before 0 the state is 0
    y.push_back(sum / static_cast<double>(w));
  }
  return y;
}

TEST(MovingAverage, MeanOfThePreviousInputsNotTheCurrent) {
  for (std::size_t w : {1U, 2U, 4U, 13U}) {
    SCOPED_TRACE(testing::Message() << "w = " << w);
    const StateSpace filter = moving_average(w);
    EXPECT_EQ(filter.nstates(), w);
    EXPECT_TRUE(filter.is_strictly_proper());
    EXPECT_EQ(filter.feedthrough(), 0.0);
    const auto u = wiggle(60);
    const auto expected = moving_average_by_hand(w, u);
    expect_sequences_near(simulate_eigen(filter, u), expected, 1e-13);
    expect_sequences_near(simulate_span(filter, u), expected, 1e-13);
    EXPECT_EQ(simulate_span(filter, u)[0], 0.0);  // nothing before step 0, and u[0] itself is excluded
    EXPECT_NEAR(filter.dcgain(), 1.0, 1e-12);
    EXPECT_TRUE(filter.is_stable());
  }
  EXPECT_THROW(moving_average(0), std::invalid_argument);
}

TEST(MovingAverage, LongWindowOnTheHotPath) {
  const std::size_t w = 1000;
  const StateSpace filter = moving_average(w);
  const auto u = wiggle(1500);
  expect_sequences_near(simulate_span(filter, u), moving_average_by_hand(w, u), 1e-12);
}

TEST(StateSpace, RejectsBadSizes) {
  using M = Eigen::MatrixXd;
  const M A = M::Identity(2, 2) * 0.5, B = M::Ones(2, 1), C = M::Ones(1, 2), D = M::Zero(1, 1);
  EXPECT_NO_THROW(StateSpace(A, B, C, D));
  EXPECT_THROW(StateSpace(M::Ones(2, 3), B, C, D), std::invalid_argument);  // A not square
  EXPECT_THROW(StateSpace(A, M::Ones(3, 1), C, D), std::invalid_argument);  // B rows != n
  EXPECT_THROW(StateSpace(A, M::Ones(2, 2), C, D), std::invalid_argument);  // two inputs
  EXPECT_THROW(StateSpace(A, B, M::Ones(1, 3), D), std::invalid_argument);  // C cols != n
  EXPECT_THROW(StateSpace(A, B, M::Ones(2, 2), D), std::invalid_argument);  // two outputs
  EXPECT_THROW(StateSpace(A, B, C, M::Zero(1, 2)), std::invalid_argument);  // D not 1 x 1
  EXPECT_THROW(StateSpace(A, B, C, M::Zero(0, 0)), std::invalid_argument);
}

TEST(StateSpace, RejectsNonFiniteEntries) {
  using M = Eigen::MatrixXd;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  M A = M::Identity(2, 2) * 0.5;
  const M B = M::Ones(2, 1), C = M::Ones(1, 2), D = M::Zero(1, 1);
  A(1, 0) = nan;
  EXPECT_THROW(StateSpace(A, B, C, D), std::invalid_argument);
  M B_bad = B;
  B_bad(0, 0) = inf;
  EXPECT_THROW(StateSpace(M::Identity(2, 2), B_bad, C, D), std::invalid_argument);
  M C_bad = C;
  C_bad(0, 1) = -inf;
  EXPECT_THROW(StateSpace(M::Identity(2, 2), B, C_bad, D), std::invalid_argument);
  EXPECT_THROW(StateSpace(M::Identity(2, 2), B, C, M::Constant(1, 1, nan)), std::invalid_argument);
}

TEST(StateSpace, StaticGain) {
  const StateSpace gain(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                        Eigen::MatrixXd::Constant(1, 1, 2.5));
  EXPECT_EQ(gain.nstates(), 0U);
  EXPECT_EQ(gain.poles().size(), 0);
  EXPECT_EQ(gain.spectral_radius(), 0.0);
  EXPECT_TRUE(gain.is_stable());
  EXPECT_FALSE(gain.is_strictly_proper());
  EXPECT_EQ(gain.dcgain(), 2.5);
  // The span form with empty views into distinct buffers; StaticGainSteppedWithEmptyStateVectors below
  // steps it with empty std::vectors, whose data() are both null.
  std::array<double, 1> x{}, x_next{};
  EXPECT_EQ(gain.output(std::span<const double>(x.data(), 0), -2.0), -5.0);
  EXPECT_NO_THROW(gain.next_state(std::span<const double>(x.data(), 0), -2.0, std::span<double>(x_next.data(), 0)));
  EXPECT_EQ(simulate_eigen(gain, {1.0, -2.0, 4.0}), (std::vector<double>{2.5, -5.0, 10.0}));
}

// Two empty std::vectors both have data() == nullptr; empty spans cannot overlap, so a static gain
// (nstates 0, e.g. Controller::constant) steps with empty state vectors.
TEST(StateSpace, StaticGainSteppedWithEmptyStateVectors) {
  const StateSpace gain(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                        Eigen::MatrixXd::Constant(1, 1, 2.5));
  EXPECT_EQ(simulate_span(gain, {1.0, -2.0, 4.0}), (std::vector<double>{2.5, -5.0, 10.0}));
}

StateSpace rotation(double radius, double angle) {
  Eigen::MatrixXd A(2, 2);
  A << radius * std::cos(angle), -radius * std::sin(angle), radius * std::sin(angle), radius * std::cos(angle);
  Eigen::MatrixXd C(1, 2);
  C << 1.0, 0.5;
  return StateSpace(A, Eigen::MatrixXd::Ones(2, 1), C, Eigen::MatrixXd::Constant(1, 1, 0.25));
}

TEST(StateSpace, StabilityUsesThePolesModulus) {
  // Complex poles radius * exp(+-i angle): with radius 1.2 and angle 1.2 the real parts are only 0.43.
  const StateSpace unstable = rotation(1.2, 1.2);
  EXPECT_NEAR(unstable.spectral_radius(), 1.2, 1e-12);
  EXPECT_FALSE(unstable.is_stable());
  const Eigen::VectorXcd poles = unstable.poles();
  ASSERT_EQ(poles.size(), 2);
  EXPECT_NEAR(poles(0).real(), 1.2 * std::cos(1.2), 1e-12);
  EXPECT_NEAR(std::abs(poles(0).imag()), 1.2 * std::sin(1.2), 1e-12);
  EXPECT_NEAR(poles(0).imag(), -poles(1).imag(), 1e-12);

  const StateSpace stable = rotation(0.99, 2.0);
  EXPECT_NEAR(stable.spectral_radius(), 0.99, 1e-12);
  EXPECT_TRUE(stable.is_stable());
  EXPECT_FALSE(rotation(1.0, 0.3).is_stable());
}

TEST(StateSpace, DcGainOfATwoStateSystem) {
  // C (I - A)^-1 B + D by hand, with (I - A)^-1 of a 2 x 2 from its adjugate.
  Eigen::MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0.5, 0.2, -0.1, 0.3;
  B << 1.0, 2.0;
  C << 3.0, -1.0;
  const double d = 0.7;
  const StateSpace system(A, B, C, Eigen::MatrixXd::Constant(1, 1, d));
  const double a = 1.0 - 0.5, b = -0.2, c = 0.1, e = 1.0 - 0.3;  // I - A = [a b; c e]
  const double det = a * e - b * c;
  const double v0 = (e * 1.0 - b * 2.0) / det, v1 = (-c * 1.0 + a * 2.0) / det;  // (I - A)^-1 B
  EXPECT_NEAR(system.dcgain(), 3.0 * v0 - 1.0 * v1 + d, 1e-12);
  // And the step response settles there.
  const auto y = simulate_span(system, step_input(400));
  EXPECT_NEAR(y.back(), system.dcgain(), 1e-10);
}

TEST(StateSpace, SpanAndEigenFormsAgreeOnADenseSystem) {
  Eigen::MatrixXd A(3, 3), B(3, 1), C(1, 3);
  A << 0.1, -0.3, 0.0, 0.2, 0.4, 0.1, 0.0, 0.5, -0.2;
  B << 1.0, 0.0, -2.0;
  C << 0.5, 1.5, -1.0;
  const StateSpace system(A, B, C, Eigen::MatrixXd::Constant(1, 1, -0.3));
  const auto u = wiggle(100);
  expect_sequences_near(simulate_span(system, u), simulate_eigen(system, u), 1e-13);
  // The response to an impulse is D, then C A^(k-1) B.
  const auto h = simulate_span(system, impulse(6));
  EXPECT_NEAR(h[0], -0.3, 1e-15);
  Eigen::MatrixXd power = Eigen::MatrixXd::Identity(3, 3);
  for (std::size_t k = 1; k < h.size(); ++k) {
    EXPECT_NEAR(h[k], (C * power * B)(0, 0), 1e-13) << k;
    power = power * A;
  }
}

}  // namespace
