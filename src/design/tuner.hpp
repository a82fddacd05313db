#pragma once
// Designs every suburb's controller from the linearised loop (closed_loop.hpp) for a stated trade-off
// between stationary spread and settling time, keeping Theorem 1's precondition (a lag controller's
// pole beta < 1) and adding feedforward: the controller offers pi* (the model's best constant
// incentive) at zero error, so feedback only corrects what the model gets wrong; and each filter starts
// at the reference (loop::FilterStart), so a run starts at rest at the operating point instead of
// reacting to an empty filter.
//
// The family: C_j(z) = kappa_j z / (z - beta), i.e. pi[k] = pi* + beta (pi[k-1] - pi*) + kappa_j e[k]
// (the paper's lag controller with alpha = 0), a leaky integrator; or, with `pi`, the integrator itself
// (beta = 1, outside Theorem 1). Every suburb gets the same loop gain g = kappa_j J_jj, and g is chosen
// on the coupled model (all suburbs, their own filters): the fastest settling whose predicted error
// spread stays within `spread` times the binomial floor, or, with a settling goal, the smallest spread
// that settles in time. Behind a one-step delay the poles are {0, beta - g} for one suburb, and the
// spread is about sqrt(2 / (2 - g)) times the floor: g = 0.6 settles in 4 steps at 1.2x.
//
// The leak 1 - beta decides what a model error leaves. For one suburb it is (1 - beta) / (1 - beta + g)
// of the error, but the suburbs are coupled: an error that moves every suburb the same way (drivers
// liking the City more than the model says) sees the loop gain of all incentives raised together, which
// mostly moves drivers between suburbs; on the 3-suburb scenario that direction's gain is ~1/7
// of g, and beta = 0.98 left 13-16 % of such an error. So beta is chosen on the coupled loop: the
// largest leak whose steady error (closed_loop.hpp) is at most `steady_error` of a model error in any
// direction.
#include "design/closed_loop.hpp"
#include "loop/feedback_loop.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::design {

enum class ControllerForm { lag, pi };

struct TuneGoals {
  double spread = 1.2;                      // predicted stationary error std / binomial floor, at most
  std::optional<std::size_t> settle_steps;  // settling (2 %) of the linearised loop, at most
  ControllerForm form = ControllerForm::lag;
  // lag: the largest part of a constant model error, in any direction, the loop may leave in steady state
  // (the integrator leaves none).
  double steady_error = 0.02;
};

struct SuburbDesign {
  double kappa = 0.0;        // lag: kappa; pi: ki (kp = 0)
  double beta = 1.0;         // lag: its pole; pi: 1
  double feedforward = 0.0;  // pi*
};

struct Design {
  double loop_gain = 0.0;               // g = kappa_j J_jj
  ControllerForm form = ControllerForm::lag;
  std::vector<SuburbDesign> suburbs;
  std::vector<loop::SuburbControl> controls;  // references, filters and limits as given
  LoopAnalysis analysis;
  std::vector<std::string> notes;       // goals that could not be met, suburbs that cannot be steered
};

// `current` gives the references, filters and limits to keep; J and Sigma are the suburbs' blocks at
// the operating point `feedforward` (pi*). Throws std::invalid_argument for a spread goal below 1 (no
// controller beats the floor), a steady-error goal outside (0, 1) or mismatched sizes.
Design tune(std::span<const loop::SuburbControl> current, const Eigen::MatrixXd& jacobian,
            const Eigen::MatrixXd& covariance, std::span<const double> feedforward, const TuneGoals& goals);

// The controller a SuburbDesign describes, with the given limits.
control::Controller make_controller(const SuburbDesign& d, ControllerForm form,
                                    const std::optional<control::Limits>& limits);

}  // namespace ergopark::design
