#include "control/state_space.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ergopark::control {
namespace {

std::string shape(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

}  // namespace

StateSpace::StateSpace(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd C, Eigen::MatrixXd D)
    : A_(std::move(A)), B_(std::move(B)), C_(std::move(C)), D_(std::move(D)) {
  const Eigen::Index n = A_.rows();
  if (A_.cols() != n || B_.rows() != n || B_.cols() != 1 || C_.rows() != 1 || C_.cols() != n ||
      D_.rows() != 1 || D_.cols() != 1)
    throw std::invalid_argument("state space: expected A n x n, B n x 1, C 1 x n, D 1 x 1; got A " + shape(A_) +
                                ", B " + shape(B_) + ", C " + shape(C_) + ", D " + shape(D_));
  if (!A_.allFinite() || !B_.allFinite() || !C_.allFinite() || !D_.allFinite())
    throw std::invalid_argument("state space: matrices must be finite");
  row_start_.push_back(0);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j)
      if (A_(i, j) != 0.0) {
        column_.push_back(static_cast<std::size_t>(j));
        value_.push_back(A_(i, j));
      }
    row_start_.push_back(column_.size());
  }
}

Eigen::VectorXcd StateSpace::poles() const {
  if (nstates() == 0) return {};
  return Eigen::EigenSolver<Eigen::MatrixXd>(A_, false).eigenvalues();
}

double StateSpace::spectral_radius() const {
  if (nstates() == 0) return 0.0;
  return poles().cwiseAbs().maxCoeff();
}

bool StateSpace::is_stable() const { return spectral_radius() < 1.0; }

bool StateSpace::is_strictly_proper() const { return feedthrough() == 0.0; }

double StateSpace::dcgain() const {
  if (nstates() == 0) return feedthrough();
  const Eigen::MatrixXd I_minus_A = Eigen::MatrixXd::Identity(A_.rows(), A_.cols()) - A_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(I_minus_A);
  if (!lu.isInvertible()) {
    // A pole at z = 1: an integrator, infinite gain at DC, signed by the integrator's residue C B.
    return std::copysign(std::numeric_limits<double>::infinity(), (C_ * B_)(0, 0));
  }
  return (C_ * lu.solve(B_))(0, 0) + feedthrough();
}

double StateSpace::output(const Eigen::VectorXd& x, double u) const {
  assert(x.size() == A_.rows());
  return (C_ * x)(0, 0) + feedthrough() * u;
}

Eigen::VectorXd StateSpace::next_state(const Eigen::VectorXd& x, double u) const {
  assert(x.size() == A_.rows());
  return A_ * x + B_ * u;
}

double StateSpace::output(std::span<const double> x, double u) const {
  assert(x.size() == nstates());
  double y = feedthrough() * u;
  for (std::size_t i = 0; i < x.size(); ++i) y += C_(0, static_cast<Eigen::Index>(i)) * x[i];
  return y;
}

void StateSpace::next_state(std::span<const double> x, double u, std::span<double> x_next) const {
  assert(x.size() == nstates() && x_next.size() == nstates() && (nstates() == 0 || x.data() != x_next.data()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    double sum = B_(static_cast<Eigen::Index>(i), 0) * u;
    for (std::size_t p = row_start_[i]; p < row_start_[i + 1]; ++p) sum += value_[p] * x[column_[p]];
    x_next[i] = sum;
  }
}

StateSpace lag_controller(double alpha, double beta, double kappa) {
  return StateSpace(Eigen::MatrixXd::Constant(1, 1, beta), Eigen::MatrixXd::Ones(1, 1),
                    Eigen::MatrixXd::Constant(1, 1, kappa * (beta - alpha)), Eigen::MatrixXd::Constant(1, 1, kappa));
}

StateSpace pi_controller(double kp, double ki) {
  // x[k] = sum_{i<k} e[i]; pi[k] = kp e[k] + ki (x[k] + e[k]).
  return StateSpace(Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Constant(1, 1, ki),
                    Eigen::MatrixXd::Constant(1, 1, kp + ki));
}

namespace {

// Shift register x[k] = (u[k-1], ..., u[k-n]) with output weights c.
StateSpace shift_register(std::size_t n, const Eigen::MatrixXd& c) {
  const auto size = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  for (Eigen::Index i = 1; i < size; ++i) A(i, i - 1) = 1.0;
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(size, 1);
  B(0, 0) = 1.0;
  return StateSpace(std::move(A), std::move(B), c, Eigen::MatrixXd::Zero(1, 1));
}

}  // namespace

StateSpace delay(std::size_t steps) {
  if (steps == 0) throw std::invalid_argument("delay: steps must be at least 1");
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(1, static_cast<Eigen::Index>(steps));
  C(0, static_cast<Eigen::Index>(steps) - 1) = 1.0;
  return shift_register(steps, C);
}

StateSpace moving_average(std::size_t steps) {
  if (steps == 0) throw std::invalid_argument("moving average: steps must be at least 1");
  return shift_register(steps, Eigen::MatrixXd::Constant(1, static_cast<Eigen::Index>(steps), 1.0 / static_cast<double>(steps)));
}

}  // namespace ergopark::control
