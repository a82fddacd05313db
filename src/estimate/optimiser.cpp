#include "estimate/optimiser.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ergopark::estimate {
namespace {

constexpr double kMaxStep = 2.0;

Eigen::VectorXd projected(const Eigen::VectorXd& theta, const std::vector<Parameter>& parameters) {
  Eigen::VectorXd t = theta;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    t(kk) = std::clamp(t(kk), parameters[k].lower, parameters[k].upper);
  }
  return t;
}

// Free parameters that may move: not fixed, and not at a bound with the gradient pointing out of the box.
std::vector<Eigen::Index> moving(const Eigen::VectorXd& theta, const Eigen::VectorXd& g, const std::vector<Parameter>& parameters) {
  std::vector<Eigen::Index> m;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const auto kk = static_cast<Eigen::Index>(k);
    const Parameter& p = parameters[k];
    if (p.fixed || (theta(kk) <= p.lower && g(kk) < 0.0) || (theta(kk) >= p.upper && g(kk) > 0.0)) continue;
    m.push_back(kk);
  }
  return m;
}

double relative_gradient(const Eigen::VectorXd& theta, const Eigen::VectorXd& g, double value, const std::vector<Eigen::Index>& m) {
  double r = 0.0;
  for (const auto k : m) r = std::max(r, std::abs(g(k)) * std::max(std::abs(theta(k)), 1.0));
  return r / std::max(std::abs(value), 1.0);
}

}  // namespace

OptimiserResult maximise(const Likelihood& f, const std::vector<Parameter>& parameters, Eigen::VectorXd start,
                         const OptimiserSettings& settings) {
  OptimiserResult r;
  r.theta = projected(start, parameters);
  Evaluation e = f.evaluate(r.theta, Need::hessian);
  ++r.evaluations;
  const auto finish = [&] {
    r.value = e.value;
    r.gradient = e.gradient;
    r.hessian = std::move(e.hessian);
    r.scores = std::move(e.scores);
    return r;
  };
  if (!std::isfinite(e.value)) {
    r.message = "the log-likelihood is not finite at the start values";
    return finish();
  }
  const auto K = r.theta.size();
  for (;;) {
    const std::vector<Eigen::Index> m = moving(r.theta, e.gradient, parameters);
    r.relative_gradient = relative_gradient(r.theta, e.gradient, e.value, m);
    if (r.relative_gradient < settings.tolerance) {
      r.converged = true;
      r.message = fmt::format("relative gradient {:.2g} below the tolerance {:.2g}", r.relative_gradient, settings.tolerance);
      break;
    }
    if (r.iterations == settings.max_iterations) {
      r.message = fmt::format("stopped after {} iterations with a relative gradient of {:.2g}", r.iterations, r.relative_gradient);
      break;
    }
    const auto M = static_cast<Eigen::Index>(m.size());
    Eigen::VectorXd g(M), step_m(M);
    for (Eigen::Index a = 0; a < M; ++a) g(a) = e.gradient(m[static_cast<std::size_t>(a)]);
    Eigen::MatrixXd A(M, M);  // the negative Hessian
    for (Eigen::Index a = 0; a < M; ++a)
      for (Eigen::Index b = 0; b < M; ++b) A(a, b) = -e.hessian(m[static_cast<std::size_t>(a)], m[static_cast<std::size_t>(b)]);
    // Newton's step, on A's eigenvalues made positive: their absolute values, at least 1e-8 of the
    // largest. Where the log-likelihood is concave (the logit; the mixed logit near its optimum) that is
    // Newton's step itself; elsewhere (a mixed logit far from its optimum, a parameter not identified,
    // which the check afterwards names) still an ascent direction scaled by the curvature.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
    const Eigen::ArrayXd lambda = eig.eigenvalues().array().abs();
    step_m = eig.eigenvectors() * ((eig.eigenvectors().transpose() * g).array() / lambda.max(1e-8 * lambda.maxCoeff())).matrix();
    if (!step_m.allFinite() || step_m.dot(g) <= 0.0) step_m = g / std::max(1.0, g.norm());
    Eigen::VectorXd step = Eigen::VectorXd::Zero(K);
    for (Eigen::Index a = 0; a < M; ++a) step(m[static_cast<std::size_t>(a)]) = step_m(a);
    // No parameter moves by more than kMaxStep times its size (at least 1) in one step: a first step
    // from a poor start can be enormous, and a simulated or integrated likelihood far from any optimum is
    // as slow to evaluate as it is useless.
    double scale = 1.0;
    for (Eigen::Index k = 0; k < K; ++k)
      scale = std::min(scale, kMaxStep * std::max(1.0, std::abs(r.theta(k))) / std::max(std::abs(step(k)), 1e-300));
    step *= scale;
    double alpha = 1.0;
    Evaluation trial;
    Eigen::VectorXd next;
    bool accepted = false;
    for (int halving = 0; halving < 40; ++halving, alpha *= 0.5) {
      next = projected(r.theta + alpha * step, parameters);
      trial = f.evaluate(next, Need::hessian);
      ++r.evaluations;
      if (std::isfinite(trial.value) && trial.value >= e.value + 1e-4 * e.gradient.dot(next - r.theta)) {
        accepted = true;
        break;
      }
    }
    ++r.iterations;
    // Within rounding of the optimum the steps stop paying: no change of the log-likelihood at all.
    if (accepted && trial.value - e.value <= 1e-15 * std::abs(e.value) && r.relative_gradient < std::sqrt(settings.tolerance)) {
      r.theta = next;
      e = std::move(trial);
      r.converged = true;
      r.message = fmt::format("no further improvement within rounding (relative gradient {:.2g})", r.relative_gradient);
      break;
    }
    if (!accepted) {
      r.message = fmt::format("the line search found no better point (relative gradient {:.2g})", r.relative_gradient);
      r.converged = r.relative_gradient < std::sqrt(settings.tolerance);
      break;
    }
    r.theta = next;
    e = std::move(trial);
  }
  return finish();
}

}  // namespace ergopark::estimate
