#pragma once
// The mixed logit tests' reference integrals: given a rule's points (a weight and the coefficients
// there), each individual's likelihood P_i = sum_q w_q prod_t P_logit(c_it | beta_q) and the second
// moment of its integrand, summed into the log-likelihood and the variance of a simulated one.
#include "estimate/likelihood.hpp"
#include "estimate/model.hpp"

#include <Eigen/Core>

#include <cmath>
#include <utility>
#include <vector>

namespace ergopark::estimate {

struct Reference {
  double log_likelihood = 0.0;
  // sum_i Var(L_i(z)) / P_i^2: R times the variance of a log-likelihood simulated with R independent
  // draws (the delta method).
  double simulation_variance = 0.0;
};

// points: (weight, theta with the random coefficients at the point's values and no spread).
inline Reference reference_integral(const Design& d, const std::vector<std::pair<double, Eigen::VectorXd>>& points) {
  const LogitLikelihood logit(d);
  std::vector<double> p(d.individuals(), 0.0), p2(d.individuals(), 0.0);
  for (const auto& [w, at] : points) {
    const Eigen::MatrixXd probabilities = logit.probabilities(at);
    for (std::size_t i = 0; i < d.individuals(); ++i) {
      double like = 1.0;
      for (std::size_t n = d.individual_start[i]; n < d.individual_start[i + 1]; ++n)
        like *= probabilities(static_cast<Eigen::Index>(n), d.chosen[n]);
      p[i] += w * like;
      p2[i] += w * like * like;
    }
  }
  Reference r;
  for (std::size_t i = 0; i < d.individuals(); ++i) {
    r.log_likelihood += std::log(p[i]);
    r.simulation_variance += (p2[i] - p[i] * p[i]) / (p[i] * p[i]);
  }
  return r;
}

}  // namespace ergopark::estimate
