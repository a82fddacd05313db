#pragma once
// Discrete-time, linear shift-invariant, single-input single-output systems, the controllers C_j and
// filters F_j of the paper's Fig. 2:
//   x[k+1] = A x[k] + B u[k]
//   y[k]   = C x[k] + D u[k]
// Names follow python-control (StateSpace, poles, dcgain, is_stable, nstates). A StateSpace is an
// immutable description; the state x lives with the caller, so one description serves every run.
#include <Eigen/Core>

#include <span>
#include <vector>

namespace ergopark::control {

// How a run's filter starts: empty (every state 0, the paper's), or as if it had measured the reference
// for ever (yhat[0] = dcgain * r: no error before the first measurement, so a loop with feedforward
// starts at rest at its operating point instead of reacting to an empty filter).
enum class FilterStart { zero, reference };

class StateSpace {
 public:
  // A is n x n, B n x 1, C 1 x n, D 1 x 1 (n may be 0: a static gain D). Throws std::invalid_argument
  // on other sizes or non-finite entries.
  StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D);

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::MatrixXd& C() const { return C_; }
  const Eigen::MatrixXd& D() const { return D_; }
  std::size_t nstates() const { return static_cast<std::size_t>(A_.rows()); }
  double feedthrough() const { return D_(0, 0); }

  Eigen::VectorXcd poles() const;   // eigenvalues of A
  double spectral_radius() const;   // max |pole|; 0 for a static gain
  bool is_stable() const;           // spectral radius < 1 (Theorem 1's precondition)
  bool is_strictly_proper() const;  // D == 0: y[k] does not depend on u[k]
  double dcgain() const;            // C (I - A)^-1 B + D; +-inf when A has a pole at 1

  double output(const Eigen::VectorXd& x, double u) const;
  Eigen::VectorXd next_state(const Eigen::VectorXd& x, double u) const;

  // The hot-path form of output/next_state on raw spans, allocation-free and O(nonzeros of A), so a
  // moving average over 1000 steps costs 1000 operations, not 10^6. x and x_next must not overlap.
  double output(std::span<const double> x, double u) const;
  void next_state(std::span<const double> x, double u, std::span<double> x_next) const;

 private:
  Eigen::MatrixXd A_, B_, C_, D_;
  // A in compressed-row form for the hot path.
  std::vector<std::size_t> row_start_;
  std::vector<std::size_t> column_;
  std::vector<double> value_;
};

// The paper's lag controller pi[k] = beta pi[k-1] + kappa (e[k] - alpha e[k-1]), i.e.
// C(z) = kappa (z - alpha) / (z - beta), in its minimal one-state realisation:
//   x[k+1] = beta x[k] + e[k],  pi[k] = kappa (beta - alpha) x[k] + kappa e[k].  Pole: beta.
StateSpace lag_controller(double alpha, double beta, double kappa);

// Discrete PI controller pi[k] = pi[k-1] + kp (e[k] - e[k-1]) + ki e[k]: pole at 1, so it is only
// marginally stable and falls outside Theorem 1.
StateSpace pi_controller(double kp, double ki);

// Pure delay y[k] = u[k - steps], steps >= 1 (a shift register; all poles at 0).
StateSpace delay(std::size_t steps);

// Moving average of the last `steps` inputs, excluding the current one: y[k] = mean(u[k-steps..k-1]).
// Strictly proper, as a filter in the loop must be (y[k] feeds the incentive that causes u[k]).
StateSpace moving_average(std::size_t steps);

}  // namespace ergopark::control
