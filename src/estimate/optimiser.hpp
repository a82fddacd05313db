#pragma once
// Maximises a log-likelihood over the free parameters within their bounds.
//
// With an analytic Hessian (the logit): Newton's method with a backtracking (Armijo) line search. The
// logit's log-likelihood is concave, so Newton converges quadratically, in a handful of iterations, and
// the Hessian is needed anyway for the standard errors. With a scale or Box-Cox terms it is not concave:
// the negative Hessian is shifted by a multiple of the identity until positive definite (modified
// Newton), which is plain Newton near the optimum and a shortened gradient step far from it. Without one (mixed logit): BFGS on the analytic
// gradient, its first inverse Hessian from the BHHH matrix (the outer product of the individuals' scores,
// which needs no extra evaluation). Bounds are kept by projection: a parameter at a bound whose gradient
// points outwards is held there for the step, and every trial point is projected onto the box. This was
// chosen over LBFGSpp's L-BFGS-B: the problems have a few to a few dozen parameters, where a Newton or
// BFGS step on the full matrix is cheap, converges in far fewer evaluations of an expensive simulated
// likelihood, and leaves the curvature the standard errors need; L-BFGS-B's limited memory pays only
// with thousands of parameters.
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
  std::size_t iterations = 0, evaluations = 0;
  double relative_gradient = 0.0;
  bool converged = false;
  std::string message;
};

OptimiserResult maximise(const Likelihood& f, const std::vector<Parameter>& parameters, Eigen::VectorXd start,
                         const OptimiserSettings& settings = {});

}  // namespace ergopark::estimate
