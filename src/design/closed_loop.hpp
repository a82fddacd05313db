#pragma once
// The loop of Fig. 2 linearised at the operating point pi*. Around pi*, the drivers respond as
//   y[k] - E[y*] = J (pi[k] - pi*) + w[k],   w[k] white with covariance Sigma (independent draws),
// with J and Sigma the logit's (choice/response.hpp) or measured on a plant. Each suburb's filter
// F_j and controller C_j keep their own state-space form; stacking them with J gives one LTI system
// driven by w, whose poles decide stability and whose stationary covariance (a discrete Lyapunov
// equation) predicts the per-step spread of every error e_j = r_j - yhat_j.
//
// Theorem 1 needs every C_j and F_j stable; that is about the blocks alone. Whether the *closed* loop
// is stable depends on the loop gain kappa_j J_jj: the paper's gains give ~26, where a lag controller
// behind a one-step delay tolerates about 1 + beta. An unstable linearisation does not diverge (the
// logit saturates): the loop herds, swinging between all and nothing, and that herding law is the
// unique invariant measure Theorem 1 promises.
#include "loop/feedback_loop.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace ergopark::design {

struct LoopAnalysis {
  Eigen::VectorXcd poles;           // of the linearised closed loop
  double spectral_radius = 0.0;
  bool stable = false;              // spectral radius < 1
  std::vector<double> error_std;    // predicted stationary std of e_j per step (infinite when unstable)
  std::vector<double> occupancy_std;  // and of y_j itself: the day-to-day spread a planner sees
  std::vector<double> floor;        // binomial floor sqrt(Sigma_jj)
  std::optional<std::size_t> settling_steps;  // steps for the slowest mode to fall to 2 %
  // What a constant model error leaves: if the drivers' mean occupancies are off the model's by d
  // (y = E[y*] + J (pi - pi*) + d + w), the errors settle at e = steady_error d (M x M; empty when
  // unstable). An integrator in every suburb's controller makes it 0; a leaky one (beta < 1) leaves a
  // part that depends on the direction of d, since the loop gain differs between directions: raising
  // every incentive together mostly moves drivers between suburbs, not out of the City.
  Eigen::MatrixXd steady_error;
  // The largest part of a model error the loop leaves, over every direction of d: the largest singular
  // value of steady_error (0 for integrators, 1 with no feedback; infinite when unstable).
  double steady_error_bound() const;
  // The largest error_std / floor over the suburbs (infinite when unstable).
  double spread_ratio() const;
};

// Limits are ignored (the linearisation holds inside them). J and Sigma are the suburbs' M x M blocks.
LoopAnalysis analyse(std::span<const loop::SuburbControl> suburbs, const Eigen::MatrixXd& jacobian,
                     const Eigen::MatrixXd& covariance);

// The steady_error matrix of LoopAnalysis alone (meaningful only for a stable loop), cheaper than analyse.
Eigen::MatrixXd steady_error(std::span<const loop::SuburbControl> suburbs, const Eigen::MatrixXd& jacobian);

// Steps for a mode of radius rho to fall to 2 % of its start: the usual settling criterion.
std::size_t settling_steps(double spectral_radius);

}  // namespace ergopark::design
