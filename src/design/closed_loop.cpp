#include "design/closed_loop.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace ergopark::design {
namespace {

// P = A P A^T + Q by doubling (Smith): P = sum_k A^k Q (A^T)^k, summed 2^i terms at a time, so even a
// spectral radius of 0.999 needs only ~20 products.
Eigen::MatrixXd stationary_covariance(Eigen::MatrixXd A, Eigen::MatrixXd Q) {
  for (int i = 0; i < 64; ++i) {
    const Eigen::MatrixXd next = Q + A * Q * A.transpose();
    const double change = (next - Q).cwiseAbs().maxCoeff();
    Q = next;
    A = A * A;
    if (change <= 1e-14 * std::max(1.0, Q.cwiseAbs().maxCoeff())) break;
  }
  return Q;
}

}  // namespace

double LoopAnalysis::spread_ratio() const {
  double worst = 0.0;
  for (std::size_t j = 0; j < error_std.size(); ++j)
    worst = std::max(worst, floor[j] > 0.0 ? error_std[j] / floor[j] : (error_std[j] > 0.0 ? std::numeric_limits<double>::infinity() : 1.0));
  return worst;
}

double LoopAnalysis::steady_error_bound() const {
  if (!stable) return std::numeric_limits<double>::infinity();
  if (steady_error.size() == 0) return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(steady_error).singularValues()(0);
}

std::size_t settling_steps(double spectral_radius) {
  if (spectral_radius <= 1e-12) return 1;
  if (spectral_radius >= 1.0) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(std::ceil(std::log(0.02) / std::log(spectral_radius)));
}

namespace {

// The stacked system in deviations from the operating point (r_j = E[y_j*], pi* absorbed by the
// controller's offset), driven by the drivers' noise w:
//   e = -Cf xf,  pi = Cc xc + Dc e,  y = J pi + w
//   xc' = Ac xc + Bc e,  xf' = Af xf + Bf y
// State: every controller's state, then every filter's.
struct Stacked {
  Eigen::MatrixXd A, Bw, Ce, Cy;  // x' = A x + Bw w; e = Ce x; y = Cy x + w
};

Stacked stack(std::span<const loop::SuburbControl> suburbs, const Eigen::MatrixXd& jacobian) {
  const auto m = static_cast<Eigen::Index>(suburbs.size());
  assert(jacobian.rows() == m && jacobian.cols() == m);
  Eigen::Index nc = 0, nf = 0;
  for (const auto& s : suburbs) {
    nc += static_cast<Eigen::Index>(s.controller.nstates());
    nf += static_cast<Eigen::Index>(s.filter.nstates());
  }
  Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(nc, nc), Bc = Eigen::MatrixXd::Zero(nc, m), Cc = Eigen::MatrixXd::Zero(m, nc),
                  Dc = Eigen::MatrixXd::Zero(m, m), Af = Eigen::MatrixXd::Zero(nf, nf), Bf = Eigen::MatrixXd::Zero(nf, m),
                  Cf = Eigen::MatrixXd::Zero(m, nf);
  Eigen::Index ic = 0, jf = 0;
  for (Eigen::Index j = 0; j < m; ++j) {
    const auto& c = suburbs[static_cast<std::size_t>(j)].controller.system();
    const auto& f = suburbs[static_cast<std::size_t>(j)].filter;
    const auto n1 = static_cast<Eigen::Index>(c.nstates()), n2 = static_cast<Eigen::Index>(f.nstates());
    Ac.block(ic, ic, n1, n1) = c.A();
    Bc.block(ic, j, n1, 1) = c.B();
    Cc.block(j, ic, 1, n1) = c.C();
    Dc(j, j) = c.feedthrough();
    Af.block(jf, jf, n2, n2) = f.A();
    Bf.block(jf, j, n2, 1) = f.B();
    Cf.block(j, jf, 1, n2) = f.C();
    ic += n1;
    jf += n2;
  }
  const Eigen::Index n = nc + nf;
  Stacked out;
  out.A.resize(n, n);
  out.A.topLeftCorner(nc, nc) = Ac;
  out.A.topRightCorner(nc, nf) = -Bc * Cf;
  out.A.bottomLeftCorner(nf, nc) = Bf * jacobian * Cc;
  out.A.bottomRightCorner(nf, nf) = Af - Bf * jacobian * Dc * Cf;
  out.Bw = Eigen::MatrixXd::Zero(n, m);
  out.Bw.bottomRows(nf) = Bf;
  out.Ce = Eigen::MatrixXd::Zero(m, n);
  out.Ce.rightCols(nf) = -Cf;
  // y = J pi + w, with pi a function of the state only.
  out.Cy.resize(m, n);
  out.Cy.leftCols(nc) = jacobian * Cc;
  out.Cy.rightCols(nf) = -jacobian * Dc * Cf;
  return out;
}

// A constant d enters where w does; at rest x = A x + Bw d, so e = Ce (I - A)^-1 Bw d.
Eigen::MatrixXd steady_error(const Stacked& s) {
  return s.Ce * (Eigen::MatrixXd::Identity(s.A.rows(), s.A.cols()) - s.A).partialPivLu().solve(s.Bw);
}

}  // namespace

Eigen::MatrixXd steady_error(std::span<const loop::SuburbControl> suburbs, const Eigen::MatrixXd& jacobian) {
  return steady_error(stack(suburbs, jacobian));
}

LoopAnalysis analyse(std::span<const loop::SuburbControl> suburbs, const Eigen::MatrixXd& jacobian,
                     const Eigen::MatrixXd& covariance) {
  const auto m = static_cast<Eigen::Index>(suburbs.size());
  assert(covariance.rows() == m && covariance.cols() == m);
  const Stacked sys = stack(suburbs, jacobian);
  const Eigen::MatrixXd& A = sys.A;
  const Eigen::Index n = A.rows();

  LoopAnalysis result;
  if (n > 0) {
    result.poles = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
    result.spectral_radius = result.poles.cwiseAbs().maxCoeff();
  }
  result.stable = result.spectral_radius < 1.0;
  for (Eigen::Index j = 0; j < m; ++j) result.floor.push_back(std::sqrt(std::max(0.0, covariance(j, j))));
  if (!result.stable) {
    result.error_std.assign(static_cast<std::size_t>(m), std::numeric_limits<double>::infinity());
    result.occupancy_std = result.error_std;
    return result;
  }
  result.settling_steps = settling_steps(result.spectral_radius);
  result.steady_error = steady_error(sys);  // I - A is invertible: every pole is inside the unit circle
  const Eigen::MatrixXd P = stationary_covariance(A, sys.Bw * covariance * sys.Bw.transpose());
  const Eigen::MatrixXd E = sys.Ce * P * sys.Ce.transpose();
  const Eigen::MatrixXd Y = sys.Cy * P * sys.Cy.transpose() + covariance;  // w adds Sigma
  for (Eigen::Index j = 0; j < m; ++j) {
    result.error_std.push_back(std::sqrt(std::max(0.0, E(j, j))));
    result.occupancy_std.push_back(std::sqrt(std::max(0.0, Y(j, j))));
  }
  return result;
}

}  // namespace ergopark::design
