#include "estimate/optimiser.hpp"

#include <Eigen/Cholesky>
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
  const bool newton = f.analytic_hessian();
  OptimiserResult r;
  r.theta = projected(start, parameters);
  Evaluation e = f.evaluate(r.theta, newton ? Need::hessian : Need::scores);
  ++r.evaluations;
  if (!std::isfinite(e.value)) {
    r.message = "the log-likelihood is not finite at the start values";
    r.value = e.value;
    r.gradient = e.gradient;
    return r;
  }
  const auto K = r.theta.size();
  // BFGS's approximation of the inverse of the negative Hessian, over all parameters (rows of those that
  // do not move are ignored).
  Eigen::MatrixXd inverse;
  if (!newton) {
    // Over the free parameters only: a fixed one is often collinear with the others (the constant of the
    // reference alternative), which would make the full matrix singular.
    std::vector<Eigen::Index> free;
    for (std::size_t k = 0; k < parameters.size(); ++k)
      if (!parameters[k].fixed) free.push_back(static_cast<Eigen::Index>(k));
    const auto F = static_cast<Eigen::Index>(free.size());
    Eigen::MatrixXd s(e.scores.rows(), F);
    for (Eigen::Index a = 0; a < F; ++a) s.col(a) = e.scores.col(free[static_cast<std::size_t>(a)]);
    const Eigen::MatrixXd bhhh = s.transpose() * s + 1e-8 * Eigen::MatrixXd::Identity(F, F);
    const Eigen::MatrixXd small = bhhh.ldlt().solve(Eigen::MatrixXd::Identity(F, F));
    inverse = Eigen::MatrixXd::Zero(K, K);
    for (Eigen::Index a = 0; a < F; ++a)
      for (Eigen::Index b = 0; b < F; ++b) inverse(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]) = small(a, b);
  }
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
    Eigen::MatrixXd A(M, M);  // the negative Hessian (Newton) or the inverse approximation (BFGS)
    for (Eigen::Index a = 0; a < M; ++a)
      for (Eigen::Index b = 0; b < M; ++b)
        A(a, b) = newton ? -e.hessian(m[static_cast<std::size_t>(a)], m[static_cast<std::size_t>(b)])
                         : inverse(m[static_cast<std::size_t>(a)], m[static_cast<std::size_t>(b)]);
    if (newton && f.concave()) {
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
      step_m = ldlt.solve(g);
      // Concave in theory; a singular or indefinite matrix (a parameter not identified) falls back to the
      // gradient, and the identification check afterwards names the culprit.
      if (ldlt.info() != Eigen::Success || !step_m.allFinite() || step_m.dot(g) <= 0.0) step_m = g / std::max(1.0, g.norm());
    } else if (newton) {
      // Not concave (a scale, a Box-Cox exponent): away from the optimum the negative Hessian may be
      // indefinite, and its Newton step leads anywhere. Shifted by mu I until positive definite
      // (Levenberg-Marquardt's modified Newton): the full Newton step where it is, near the optimum.
      const double size = std::max(A.diagonal().cwiseAbs().maxCoeff(), 1e-300);
      for (double mu = 0.0;; mu = std::max(2.0 * mu, 1e-8 * size)) {
        const Eigen::LLT<Eigen::MatrixXd> llt(A + mu * Eigen::MatrixXd::Identity(M, M));
        if (llt.info() == Eigen::Success) {
          step_m = llt.solve(g);
          break;
        }
      }
    } else {
      step_m = A * g;
      if (step_m.dot(g) <= 0.0) step_m = g / std::max(1.0, g.norm());
    }
    Eigen::VectorXd step = Eigen::VectorXd::Zero(K);
    for (Eigen::Index a = 0; a < M; ++a) step(m[static_cast<std::size_t>(a)]) = step_m(a);
    // No parameter moves by more than kMaxStep times its size (at least 1) in one step: a first BFGS step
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
      trial = f.evaluate(next, newton ? Need::hessian : Need::value_and_gradient);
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
    if (!newton) {
      // BFGS update of the inverse of the negative Hessian, skipped when the curvature is not positive.
      const Eigen::VectorXd s = next - r.theta, y = e.gradient - trial.gradient;
      const double sy = s.dot(y);
      if (sy > 1e-12 * s.norm() * y.norm()) {
        const Eigen::VectorXd hy = inverse * y;
        inverse += ((sy + y.dot(hy)) / (sy * sy)) * s * s.transpose() - (hy * s.transpose() + s * hy.transpose()) / sy;
      }
    }
    r.theta = next;
    e = std::move(trial);
  }
  r.value = e.value;
  r.gradient = e.gradient;
  return r;
}

}  // namespace ergopark::estimate
