#include "estimate/likelihood.hpp"

#include <cmath>

namespace ergopark::estimate {
namespace {

// p_j = exp(v_j) / sum over the available alternatives (0 where unavailable); returns log of that sum.
double choice_probabilities(const std::uint8_t* available, const Eigen::VectorXd& v, Eigen::VectorXd& p) {
  double top = -INFINITY;
  for (Eigen::Index j = 0; j < v.size(); ++j)
    if (available[j]) top = std::max(top, v(j));
  double total = 0.0;
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    p(j) = available[j] ? std::exp(v(j) - top) : 0.0;
    total += p(j);
  }
  p /= total;
  return top + std::log(total);
}

}  // namespace

void LogitLikelihood::utilities(std::size_t n, const Eigen::VectorXd& theta, const Eigen::VectorXd& xtheta,
                                bool gradients, Utilities& u) const {
  const auto J = static_cast<Eigen::Index>(d_.alternatives), row = static_cast<Eigen::Index>(n) * J;
  const auto nn = static_cast<Eigen::Index>(n);
  u.inner = xtheta.segment(row, J);
  if (gradients) u.inner_gradient = d_.x.middleRows(row, J);
  u.boxcox.resize(d_.boxcox.size());
  for (std::size_t t = 0; t < d_.boxcox.size(); ++t) {
    const BoxCoxTerm& term = d_.boxcox[t];
    const auto j = static_cast<Eigen::Index>(term.alternative), b = static_cast<Eigen::Index>(term.parameter),
               l = static_cast<Eigen::Index>(term.lambda);
    const BoxCox bc = u.boxcox[t] = boxcox(term.x(nn), theta(l));
    u.inner(j) += theta(b) * bc.value;
    if (gradients) {
      u.inner_gradient(j, b) += bc.value;
      u.inner_gradient(j, l) += theta(b) * bc.d1;
    }
  }
  const bool scaled = d_.scale.size() != 0;
  u.scale = scaled ? d_.scale.row(nn).dot(theta) : 1.0;
  u.v = u.scale * u.inner;
  if (!gradients) return;
  u.gradient = u.scale * u.inner_gradient;
  if (scaled) u.gradient.noalias() += u.inner * d_.scale.row(nn);
}

Evaluation LogitLikelihood::evaluate(const Eigen::VectorXd& theta, Need need) const {
  const std::size_t N = d_.observations(), J = d_.alternatives;
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  const bool linear = d_.linear();
  const Eigen::VectorXd xtheta = d_.x * theta;
  Evaluation e;
  e.gradient = Eigen::VectorXd::Zero(K);
  if (need == Need::hessian) e.hessian = Eigen::MatrixXd::Zero(K, K);
  Eigen::MatrixXd observation_scores;
  if (need == Need::hessian) observation_scores.resize(static_cast<Eigen::Index>(N), K);
  Eigen::VectorXd p(static_cast<Eigen::Index>(J)), v(static_cast<Eigen::Index>(J)), xbar(K), dx(K), q(K);
  Utilities u;
  for (std::size_t n = 0; n < N; ++n) {
    const auto row = static_cast<Eigen::Index>(n * J);
    if (linear) {
      v = xtheta.segment(row, static_cast<Eigen::Index>(J));
    } else {
      utilities(n, theta, xtheta, true, u);
      v = u.v;
    }
    const double log_sum = choice_probabilities(&d_.available[n * J], v, p);
    const double w = d_.weight(static_cast<Eigen::Index>(n));
    const auto c = static_cast<Eigen::Index>(d_.chosen[n]);
    e.value += w * (v(c) - log_sum);
    // G: the utilities' gradients (the regressors themselves when linear).
    const auto accumulate = [&](const auto& G) {
      xbar.noalias() = G.transpose() * p;
      dx = G.row(c).transpose() - xbar;
      e.gradient += w * dx;
      if (need == Need::hessian) observation_scores.row(static_cast<Eigen::Index>(n)) = w * dx.transpose();
      if (need == Need::hessian)
        for (std::size_t j = 0; j < J; ++j) {
          const auto jj = static_cast<Eigen::Index>(j);
          if (p(jj) == 0.0) continue;
          dx = G.row(jj).transpose() - xbar;
          e.hessian.noalias() -= (w * p(jj)) * dx * dx.transpose();
        }
    };
    if (linear) {
      accumulate(d_.x.middleRows(row, static_cast<Eigen::Index>(J)));
      continue;
    }
    accumulate(u.gradient);
    if (need != Need::hessian) continue;
    // sum_j a_j d2V_j, a_j = 1[j chosen] - P_j: with V_j = s U_j, d2V_j = s d2U_j + z dU_j^T + dU_j z^T
    // (z = ds/dtheta), and a Box-Cox term's d2U is d1 (e_b e_l^T + e_l e_b^T) + theta_b d2 e_l e_l^T.
    Eigen::VectorXd a = -p;
    a(c) += 1.0;
    if (d_.scale.size() != 0) {
      q.noalias() = u.inner_gradient.transpose() * a;
      const auto z = d_.scale.row(static_cast<Eigen::Index>(n)).transpose();
      e.hessian.noalias() += w * (z * q.transpose() + q * z.transpose());
    }
    for (std::size_t t = 0; t < d_.boxcox.size(); ++t) {
      const BoxCoxTerm& term = d_.boxcox[t];
      const double coefficient = w * u.scale * a(static_cast<Eigen::Index>(term.alternative));
      const auto b = static_cast<Eigen::Index>(term.parameter), l = static_cast<Eigen::Index>(term.lambda);
      e.hessian(b, l) += coefficient * u.boxcox[t].d1;
      e.hessian(l, b) += coefficient * u.boxcox[t].d1;
      e.hessian(l, l) += coefficient * theta(b) * u.boxcox[t].d2;
    }
  }
  if (need == Need::hessian) {
    e.scores = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(d_.individuals()), K);
    for (std::size_t i = 0; i < d_.individuals(); ++i)
      for (std::size_t n = d_.individual_start[i]; n < d_.individual_start[i + 1]; ++n)
        e.scores.row(static_cast<Eigen::Index>(i)) += observation_scores.row(static_cast<Eigen::Index>(n));
  }
  return e;
}

Eigen::MatrixXd LogitLikelihood::probabilities(const Eigen::VectorXd& theta) const {
  const std::size_t N = d_.observations(), J = d_.alternatives;
  const Eigen::VectorXd xtheta = d_.x * theta;
  Eigen::MatrixXd out(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(J));
  Eigen::VectorXd p(static_cast<Eigen::Index>(J));
  Utilities u;
  for (std::size_t n = 0; n < N; ++n) {
    if (d_.linear()) {
      u.v = xtheta.segment(static_cast<Eigen::Index>(n * J), static_cast<Eigen::Index>(J));
    } else {
      utilities(n, theta, xtheta, false, u);
    }
    choice_probabilities(&d_.available[n * J], u.v, p);
    out.row(static_cast<Eigen::Index>(n)) = p.transpose();
  }
  return out;
}

double null_log_likelihood(const Design& design) {
  double ll = 0.0;
  for (std::size_t n = 0; n < design.observations(); ++n) {
    std::size_t available = 0;
    for (std::size_t j = 0; j < design.alternatives; ++j) available += design.available[n * design.alternatives + j];
    ll -= design.weight(static_cast<Eigen::Index>(n)) * std::log(static_cast<double>(available));
  }
  return ll;
}

}  // namespace ergopark::estimate
