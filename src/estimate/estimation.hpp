#pragma once
// Maximum likelihood estimation of a model on its design, and the statistics a reviewer asks for.
//
// Standard errors: classical from the inverse of the negative Hessian H at the estimate (analytic, the
// optimiser's last); robust (sandwich, as
// Biogeme) from H^-1 B H^-1, B = sum_i s_i s_i^T over the individuals' scores s_i (the gradient of each
// individual's term w_i log P_i; with a panel, clustered by individual). With weights (WESML) the
// weights are rescaled to sum to the number of observations kept (model.hpp) and only the robust
// errors are valid: B holds the weighted scores w_i g_i, so w_i^2 g_i g_i^T (Manski and Lerman's WESML
// covariance). Biogeme and Larch have w_i g_i g_i^T, the formula of frequency weights (a row counted w_i
// times), which changes with the weights' scale; a WESML weight corrects a share and adds no data.
// p-values are two-sided under the normal. Fixed parameters have no errors.
//
// Summary statistics: LL at zero (every parameter 0: equal shares among each observation's available
// alternatives), LL with constants only (an alternative-specific constant for every alternative but the
// first, estimated: with availability varying by observation the closed form of the shares does not
// hold), rho-square 1 - LL/LL0 and adjusted 1 - (LL - K)/LL0, AIC = 2K - 2LL, BIC = K ln N - 2LL, with K
// the parameters estimated and N the observations.
//
// A Hessian singular along some direction (a parameter that is not identified: in no utility, or
// collinear with others) is bad input: scenario::InputError naming the parameters of that direction at
// their place in the model file.
#include "estimate/model.hpp"
#include "estimate/optimiser.hpp"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace ergopark::estimate {

struct ParameterEstimate {
  std::string name;
  double value = 0.0;
  bool fixed = false, at_bound = false;
  double std_err = NAN, t = NAN, p = NAN;
  double robust_std_err = NAN, robust_t = NAN, robust_p = NAN;
};

// One maximisation and its standard errors.
struct Fit {
  OptimiserResult optimiser;
  std::vector<ParameterEstimate> parameters;   // every parameter, in the model's order
  std::vector<std::string> estimated;          // the free ones, the rows of the matrices below
  Eigen::MatrixXd covariance, robust_covariance, correlation, robust_correlation;
  double seconds = 0.0;
};

struct Share {
  std::optional<double> segment;   // the segment column's value; none: all observations
  std::string alternative;
  double observed = 0.0, predicted = 0.0;  // weighted shares among the observations of the segment
  double observations = 0.0;               // weighted count of the segment
};

struct Results {
  std::string model;          // "multinomial logit", "mixed logit (...)"
  std::string integration;    // how the mixed logit's integral is computed, "" for the logit
  std::size_t rows = 0, excluded = 0, observations = 0, individuals = 0;
  bool weighted = false, panel = false;
  double final_log_likelihood = 0.0, null_log_likelihood = 0.0, constants_log_likelihood = 0.0;
  std::size_t estimated = 0;
  double rho_square = 0.0, adjusted_rho_square = 0.0, rho_square_constants = 0.0, aic = 0.0, bic = 0.0;
  Fit fit;
  // Simulation: the same model estimated with fewer draws first (it starts the final estimation), so the
  // change of the estimates with the draws shows the simulation error.
  std::optional<Fit> fewer_draws;
  std::size_t draws = 0, fewer_draws_count = 0;
  std::vector<Share> shares;
  std::string segment;        // the segment column, or ""
  double seconds = 0.0;
};

struct EstimationSettings {
  std::size_t threads = 1;    // mixed logit; results do not depend on it
  std::string segment;        // shares also by this column's values
};

Results estimate(const ModelSpec& model, const Design& design, const EstimationSettings& settings);

}  // namespace ergopark::estimate
