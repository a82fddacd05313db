#pragma once
// What the drivers do on average at incentives pi, and how that changes with pi: the logit's response,
// the plant model that the closed-loop analysis and the tuner linearise. With p_il the probability that
// driver i chooses location l (City last) and gamma_im its money weight at location m (the incentive
// weight of suburb m; for m = City the weight of the City's fee change f):
//   E[y_l]         = sum_i p_il                                   expected occupancy
//   J_lm           = dE[y_l]/dpi_m = sum_i gamma_im p_il (delta_lm - p_im)   (pi_City = f)
//   Cov[y_l, y_n]  = sum_i p_il (delta_ln - p_in)                 drivers draw independently
// sqrt(Cov[y_j, y_j]) is the binomial floor: the day-to-day spread of y_j that no controller can beat,
// since it is the spread at the best constant incentive.
#include "choice/population.hpp"

#include <Eigen/Core>

#include <span>

namespace ergopark::choice {

struct Response {
  Eigen::VectorXd expected;    // M + 1 locations
  Eigen::MatrixXd jacobian;    // (M + 1) x (M + 1): d expected / d offer (the City's column: its fee)
  Eigen::MatrixXd covariance;  // (M + 1) x (M + 1)
  // E[y] per class and location (classes x (M + 1)), for the expected choices.
  Eigen::MatrixXd class_expected;
};

// At `offer`: the incentives (M), optionally followed by the City's fee change.
Response response(const Population& population, std::span<const double> offer);
// E[y] alone (M + 1), in O(groups x locations) where the response's matrices cost O(groups x locations^2):
// what a search along one incentive asks for at every point.
Eigen::VectorXd expected_occupancy(const Population& population, std::span<const double> offer);

}  // namespace ergopark::choice
