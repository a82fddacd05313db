#pragma once
// Log-likelihoods of a Design as functions of the full parameter vector theta (every parameter of the
// model, fixed ones included), with analytic gradients and Hessians:
//   LL(theta) = sum_i w_i log P_i(theta),
// P_i the probability of individual i's choices (without a panel, each observation is an individual).
// Each individual's score (the gradient of its term w_i log P_i) gives the BHHH matrix of the robust
// (sandwich) standard errors.
#include "estimate/model.hpp"

#include <Eigen/Core>

namespace ergopark::estimate {

struct Evaluation {
  double value = 0.0;
  Eigen::VectorXd gradient;  // K
  Eigen::MatrixXd hessian;   // K x K, when asked for
  Eigen::MatrixXd scores;    // I x K, with the Hessian
};

// hessian: the Hessian and the individuals' scores too.
enum class Need { value_and_gradient, hessian };

class Likelihood {
 public:
  virtual ~Likelihood() = default;
  virtual Evaluation evaluate(const Eigen::VectorXd& theta, Need need) const = 0;
  // Concave in the parameters (a singular Hessian anywhere is then structural: a parameter not identified).
  virtual bool concave() const = 0;
  // Each observation's probability of each alternative (N x J; 0 where unavailable): the model's
  // prediction, for shares.
  virtual Eigen::MatrixXd probabilities(const Eigen::VectorXd& theta) const = 0;
};

// Multinomial logit: P_nj = exp(V_nj) / sum_{l available} exp(V_nl), V_nj = x_nj . theta;
//   dLL/dtheta = sum_n w_n (x_nc - xbar_n),  xbar_n = sum_j P_nj x_nj,
//   d2LL/dtheta2 = -sum_n w_n sum_j P_nj (x_nj - xbar_n)(x_nj - xbar_n)^T   (negative semidefinite: concave).
// Scores are summed per individual (a panel's sandwich is clustered by individual).
// With a scale or Box-Cox terms (Design::linear() false) x_nj is replaced by the gradient G_nj of V_nj in
// theta, and the Hessian gains sum_n w_n sum_j (1[j chosen] - P_nj) d2V_nj/dtheta2: no longer concave.
class LogitLikelihood : public Likelihood {
 public:
  explicit LogitLikelihood(const Design& design) : d_(design) {}
  Evaluation evaluate(const Eigen::VectorXd& theta, Need need) const override;
  bool concave() const override { return d_.linear(); }
  Eigen::MatrixXd probabilities(const Eigen::VectorXd& theta) const override;

 private:
  // A nonlinear design's utilities of one observation: V_j = s U_j, U_j = x_j . theta + Box-Cox terms.
  struct Utilities {
    Eigen::VectorXd v, inner;                 // J: V and U
    Eigen::MatrixXd gradient, inner_gradient; // J x K: dV/dtheta and dU/dtheta, when asked for
    double scale = 1.0;
    std::vector<BoxCox> boxcox;               // per Design::boxcox term
  };
  void utilities(std::size_t n, const Eigen::VectorXd& theta, const Eigen::VectorXd& xtheta, bool gradients,
                 Utilities& u) const;

  const Design& d_;
};

// log(1 / number available) summed with weights: the log-likelihood with every parameter at zero.
double null_log_likelihood(const Design& design);

}  // namespace ergopark::estimate
