#pragma once
// Maximises a log-likelihood over the free parameters within their bounds.
//
// Newton's method on the analytic Hessian with a backtracking (Armijo) line search. The logit's
// log-likelihood is concave, so Newton converges quadratically, in a handful of iterations; the mixed
// logit's is not everywhere, nor a logit's with a scale or an estimated Box-Cox exponent, so where the Hessian is not negative definite its eigenvalues are replaced by
// their absolute values (an ascent step that still follows the curvature). The Hessian is needed anyway
// for the standard errors: the last one is returned. Bounds are kept by projection: a parameter at a
// bound whose gradient points outwards is held there for the step, and every trial point is projected
// onto the box. This was chosen over LBFGSpp's L-BFGS-B and over BFGS: the problems have a few to a few
// dozen parameters, where a Newton step on the full matrix is cheap and converges in far fewer
// evaluations of an expensive simulated likelihood (on the Swissmetro mixture, 4 Newton iterations
// against BFGS's 9, which also left the standard errors 2K gradients by differences);
// limited memory pays only with thousands of parameters.
//
// Converged when the relative gradient max_k |g_k| max(|theta_k|, 1) / max(|LL|, 1) (Biogeme's measure)
// falls below the tolerance, over the free parameters not held at a bound.
#include "estimate/likelihood.hpp"
#include "estimate/model.hpp"

#include <string>
#include <vector>

namespace ergopark::estimate {

struct OptimiserSettings {
  double tolerance = 1e-8;
  std::size_t max_iterations = 500;
};

struct OptimiserResult {
  Eigen::VectorXd theta;
  double value = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian, scores;  // at theta (likelihood.hpp's Evaluation)
  std::size_t iterations = 0, evaluations = 0;
  double relative_gradient = 0.0;
  bool converged = false;
  std::string message;
};

OptimiserResult maximise(const Likelihood& f, const std::vector<Parameter>& parameters, Eigen::VectorXd start,
                         const OptimiserSettings& settings = {});

}  // namespace ergopark::estimate
