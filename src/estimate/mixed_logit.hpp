#pragma once
// Mixed logit: some coefficients random across individuals (model.hpp's RandomCoefficient), the same
// for all of an individual's observations (panel):
//   P_i(theta) = E_z[ prod_{t of i} P_logit(c_it | beta(theta, z)) ],   z ~ the coefficients' standard law,
// dP_i/dtheta = E_z[ L g ] and d2P_i/dtheta2 = E_z[ L (g g^T + H) ] with L = prod_t P_it, g and H the
// gradient and Hessian of log L (the logit's, through the coefficients' Jacobian in theta), all analytic;
// the Hessian of log P_i is then d2P_i / P_i - (dP_i / P_i)(dP_i / P_i)^T. The expectation is computed
// at a set of points z_d with weights w_d, by either
//   - simulation: Halton draws (prime bases 2, 3, ...; point i R + d of the sequence for individual i's
//     draw d, shifted modulo 1 by a uniform per dimension drawn from the seed: a Cranley-Patterson
//     rotation) or MLHS (mlhs() below), w_d = 1 / R; or
//   - adaptive quadrature (one or two random coefficients): Gauss-Kronrod (7, 15) on boxes of
//     t in (-1, 1)^dims, z = t / (1 - t^2) for the normal's support (the uniform's is [-1, 1] itself),
//     boxes bisected where the Kronrod and Gauss estimates differ most, until the summed difference is
//     below the tolerance times the largest integral (the likelihood and its gradient together).
// Individuals are evaluated in fixed blocks whose sums are added in block order, so the result is the
// same, bit for bit, for any number of threads.
#include "estimate/likelihood.hpp"
#include "estimate/model.hpp"

#include <Eigen/Core>

#include <functional>

namespace ergopark::estimate {

class MixedLikelihood : public Likelihood {
 public:
  // integration.draws and .seed for simulation; throws std::invalid_argument without random coefficients.
  MixedLikelihood(const ModelSpec& model, const Design& design, const Integration& integration, std::size_t threads);
  Evaluation evaluate(const Eigen::VectorXd& theta, Need need) const override;
  bool concave() const override { return false; }
  Eigen::MatrixXd probabilities(const Eigen::VectorXd& theta) const override;

  // How the integral is computed, in words (for the report).
  std::string describe() const;
  // Quadrature: the boxes it took for individual i at theta (the adaptivity, for tests and the report).
  std::size_t quadrature_boxes(const Eigen::VectorXd& theta, std::size_t individual) const;

 private:
  enum class Moments { gradient, hessian, marginal };
  // Sums over points z (D x dims) of individual i with weights w (D x m): for each weight column, the
  // integral of L = prod_t P_it (row 0), of its gradient (rows 1..K) and with Moments::hessian of its
  // second derivatives (rows 1 + K.., K x K by columns); with marginal, instead the integrals of each
  // observation's probabilities P_itj (rows t * J + j).
  Eigen::MatrixXd kernel(std::size_t individual, const Eigen::VectorXd& theta, const Eigen::Ref<const Eigen::ArrayXXd>& z,
                         const Eigen::MatrixXd& w, Moments moments) const;
  // The integral's vector (as kernel's, one weight column) for individual i.
  Eigen::VectorXd integrate(std::size_t individual, const Eigen::VectorXd& theta, Moments moments,
                            std::size_t* boxes = nullptr) const;
  // Runs work(i) for every individual on the threads, in fixed blocks.
  void for_blocks(const std::function<void(std::size_t first, std::size_t last, std::size_t block)>& work,
                  std::size_t blocks) const;

  const Design& d_;
  Integration integration_;
  std::size_t threads_;
  std::vector<RandomCoefficient> random_;
  Eigen::ArrayXXd draws_;  // simulation: R x (individuals * dims), column i * dims + r (contiguous per individual)
};

// The standard normal's quantile (the draws' transformation), to about 1e-16 relative (AS 241).
double normal_quantile(double u);
// Modified Latin hypercube sampling (Hess, Train and Polak 2006) for one individual and dimension: the
// R points (k + xi) / R, k < R, xi one uniform, shuffled; from a generator of (seed, individual,
// dimension) alone, so the same whatever the threads.
Eigen::ArrayXd mlhs(std::size_t R, std::uint64_t seed, std::size_t individual, std::size_t dimension);
// Point n (0-based) of the van der Corput sequence in base b: the Halton sequence's coordinate, by its
// definition (digit by digit).
double van_der_corput(std::uint64_t n, unsigned base);
// Points first, first + 1, ..., first + count - 1 of it, as van_der_corput's to an ulp, incrementally.
Eigen::ArrayXd halton_points(std::uint64_t first, std::size_t count, unsigned base);

}  // namespace ergopark::estimate
