#include "estimate/likelihood.hpp"

#include <cmath>

namespace ergopark::estimate {

Evaluation LogitLikelihood::evaluate(const Eigen::VectorXd& theta, Need need) const {
  const std::size_t N = d_.observations(), J = d_.alternatives;
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  const Eigen::VectorXd v = d_.x * theta;
  Evaluation e;
  e.gradient = Eigen::VectorXd::Zero(K);
  if (need == Need::hessian) e.hessian = Eigen::MatrixXd::Zero(K, K);
  Eigen::MatrixXd observation_scores;
  if (need == Need::scores) observation_scores.resize(static_cast<Eigen::Index>(N), K);
  Eigen::VectorXd p(static_cast<Eigen::Index>(J)), xbar(K), dx(K);
  for (std::size_t n = 0; n < N; ++n) {
    const auto row = static_cast<Eigen::Index>(n * J);
    double top = -INFINITY;
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[n * J + j]) top = std::max(top, v(row + static_cast<Eigen::Index>(j)));
    double total = 0.0;
    for (std::size_t j = 0; j < J; ++j) {
      const auto jj = static_cast<Eigen::Index>(j);
      p(jj) = d_.available[n * J + j] ? std::exp(v(row + jj) - top) : 0.0;
      total += p(jj);
    }
    p /= total;
    const double w = d_.weight(static_cast<Eigen::Index>(n));
    const auto c = static_cast<Eigen::Index>(d_.chosen[n]);
    e.value += w * (v(row + c) - top - std::log(total));
    const auto block = d_.x.middleRows(row, static_cast<Eigen::Index>(J));
    xbar.noalias() = block.transpose() * p;
    dx = block.row(c).transpose() - xbar;
    e.gradient += w * dx;
    if (need == Need::scores) observation_scores.row(static_cast<Eigen::Index>(n)) = w * dx.transpose();
    if (need == Need::hessian)
      for (std::size_t j = 0; j < J; ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        if (p(jj) == 0.0) continue;
        dx = block.row(jj).transpose() - xbar;
        e.hessian.noalias() -= (w * p(jj)) * dx * dx.transpose();
      }
  }
  if (need == Need::scores) {
    e.scores = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(d_.individuals()), K);
    for (std::size_t i = 0; i < d_.individuals(); ++i)
      for (std::size_t n = d_.individual_start[i]; n < d_.individual_start[i + 1]; ++n)
        e.scores.row(static_cast<Eigen::Index>(i)) += observation_scores.row(static_cast<Eigen::Index>(n));
  }
  return e;
}

Eigen::MatrixXd LogitLikelihood::probabilities(const Eigen::VectorXd& theta) const {
  const std::size_t N = d_.observations(), J = d_.alternatives;
  const Eigen::VectorXd v = d_.x * theta;
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(J));
  for (std::size_t n = 0; n < N; ++n) {
    double top = -INFINITY;
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[n * J + j]) top = std::max(top, v(static_cast<Eigen::Index>(n * J + j)));
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[n * J + j])
        p(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(j)) = std::exp(v(static_cast<Eigen::Index>(n * J + j)) - top);
    p.row(static_cast<Eigen::Index>(n)) /= p.row(static_cast<Eigen::Index>(n)).sum();
  }
  return p;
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
