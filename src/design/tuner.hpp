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
// that settles in time. Behind a one-step delay the poles are {0, beta - g}, and the spread is about
// sqrt(2 / (2 - g)) times the floor: g = 0.6 settles in 4 steps at 1.2x.
#include "design/closed_loop.hpp"
#include "loop/feedback_loop.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::design {

enum class ControllerForm { lag, pi };

// The lag controller's pole: a leak of 2 % per step keeps Theorem 1's precondition and leaves a
// steady error of about (1 - beta) / (1 - beta + g), 3 % at g = 0.6, of whatever the model gets wrong.
inline constexpr double kTunedBeta = 0.98;

struct TuneGoals {
  double spread = 1.2;                      // predicted stationary error std / binomial floor, at most
  std::optional<std::size_t> settle_steps;  // settling (2 %) of the linearised loop, at most
  ControllerForm form = ControllerForm::lag;
};

struct SuburbDesign {
  double kappa = 0.0;        // lag: kappa; pi: ki (kp = 0)
  double beta = kTunedBeta;  // lag only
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
// controller beats the floor) or mismatched sizes.
Design tune(std::span<const loop::SuburbControl> current, const Eigen::MatrixXd& jacobian,
            const Eigen::MatrixXd& covariance, std::span<const double> feedforward, const TuneGoals& goals);

// The controller a SuburbDesign describes, with the given limits.
control::Controller make_controller(const SuburbDesign& d, ControllerForm form,
                                    const std::optional<control::Limits>& limits);

}  // namespace ergopark::design
