#include "estimate/mixed_logit.hpp"

#include "random/random.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <thread>

namespace ergopark::estimate {
namespace {

constexpr unsigned kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
// Individuals per block of the fixed summation order.
constexpr std::size_t kBlock = 32;
// Quadrature: the most boxes per individual, a safeguard for parameters far from any optimum (where an
// integrand is a spike); the Swissmetro mixture takes 16 on average at 1e-10.
constexpr std::size_t kMaxBoxes = 400;

// One Gauss-Kronrod (7, 15) rule on [-1, 1]: 15 nodes, Kronrod weights, and the embedded Gauss
// weights (0 at the Kronrod-only nodes). Nodes and weights are Boost.Math's.
struct Rule {
  std::array<double, 15> node{}, kronrod{}, gauss{};
  Rule() {
    using GK = boost::math::quadrature::gauss_kronrod<double, 15>;
    using G = boost::math::quadrature::gauss<double, 7>;
    const auto& x = GK::abscissa();
    const auto& wk = GK::weights();
    const auto& wg = G::weights();
    for (std::size_t i = 0; i < 8; ++i) {
      node[7 + i] = x[i];
      node[7 - i] = -x[i];
      kronrod[7 + i] = kronrod[7 - i] = wk[i];
      if (i % 2 == 0) {
        assert(std::abs(G::abscissa()[i / 2] - x[i]) < 1e-15);
        gauss[7 + i] = gauss[7 - i] = wg[i / 2];
      }
    }
  }
};
const Rule& rule() {
  static const Rule r;
  return r;
}

struct Box {
  std::array<double, 2> low{}, high{};
  Eigen::VectorXd estimate;
  double error = 0.0;
};

}  // namespace

double normal_quantile(double u) { return boost::math::quantile(boost::math::normal_distribution<double>(), u); }

double van_der_corput(std::uint64_t n, unsigned base) {
  double value = 0.0, scale = 1.0 / base;
  for (; n > 0; n /= base, scale /= base) value += static_cast<double>(n % base) * scale;
  return value;
}

MixedLikelihood::MixedLikelihood(const ModelSpec& model, const Design& design, const Integration& integration,
                                 std::size_t threads)
    : d_(design), integration_(integration), threads_(std::max<std::size_t>(1, threads)),
      random_(model.random) {
  if (random_.empty()) throw std::invalid_argument("a mixed logit needs a random coefficient");
  if (random_.size() > std::size(kPrimes)) throw std::invalid_argument("at most 16 random coefficients");
  for (Eigen::Index k = 0; k < d_.x.cols(); ++k) in_utility_.push_back(!d_.x.col(k).isZero(0.0));
  if (integration_.method != IntegrationMethod::simulation) return;
  const std::size_t dims = random_.size(), R = integration_.draws, I = d_.individuals();
  draws_.resize(static_cast<Eigen::Index>(I * dims), static_cast<Eigen::Index>(R));
  std::vector<double> shift(dims);
  for (std::size_t r = 0; r < dims; ++r)
    shift[r] = static_cast<double>(random::mix64(integration_.seed ^ random::mix64(r + 1)) >> 11) * 0x1.0p-53;
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t) {
        for (std::size_t i = first; i < last; ++i)
          for (std::size_t r = 0; r < dims; ++r)
            for (std::size_t k = 0; k < R; ++k) {
              double u = van_der_corput(i * R + k + 1, kPrimes[r]) + shift[r];
              if (u >= 1.0) u -= 1.0;
              u = std::clamp(u, 0x1.0p-53, 1.0 - 0x1.0p-53);
              draws_(static_cast<Eigen::Index>(i * dims + r), static_cast<Eigen::Index>(k)) =
                  random_[r].distribution == Distribution::uniform ? 2.0 * u - 1.0 : normal_quantile(u);
            }
      },
      (I + kBlock - 1) / kBlock);
}

std::string MixedLikelihood::describe() const {
  if (integration_.method == IntegrationMethod::simulation)
    return fmt::format("simulation: {} Halton draws per individual (seed {})", integration_.draws, integration_.seed);
  return fmt::format("adaptive Gauss-Kronrod (7, 15) quadrature, relative tolerance {:.0e}", integration_.tolerance);
}

void MixedLikelihood::for_blocks(const std::function<void(std::size_t, std::size_t, std::size_t)>& work,
                                 std::size_t blocks) const {
  const std::size_t I = d_.individuals();
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t b; (b = next.fetch_add(1)) < blocks;) work(b * kBlock, std::min(I, (b + 1) * kBlock), b);
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < std::min(threads_, blocks); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

Eigen::MatrixXd MixedLikelihood::kernel(std::size_t i, const Eigen::VectorXd& theta, const Eigen::ArrayXXd& z,
                                        const Eigen::MatrixXd& w, bool marginal) const {
  const std::size_t J = d_.alternatives, dims = random_.size();
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  const Eigen::Index D = z.cols();
  const std::size_t first = d_.individual_start[i], T = d_.individual_start[i + 1] - first;
  // The coefficients at each point, and their derivatives with respect to the mean and the spread.
  std::vector<Eigen::ArrayXd> beta(dims), d_mean(dims), d_spread(dims);
  Eigen::VectorXd fixed = theta;
  for (std::size_t r = 0; r < dims; ++r) {
    const RandomCoefficient& c = random_[r];
    const double mean = theta(static_cast<Eigen::Index>(c.mean)), spread = theta(static_cast<Eigen::Index>(c.spread));
    fixed(static_cast<Eigen::Index>(c.mean)) = 0.0;
    const auto zr = z.row(static_cast<Eigen::Index>(r)).transpose();
    if (c.distribution == Distribution::lognormal) {
      beta[r] = (mean + spread * zr).exp();
      d_mean[r] = beta[r];
      d_spread[r] = beta[r] * zr;
    } else {
      beta[r] = mean + spread * zr;
      d_mean[r] = Eigen::ArrayXd::Ones(D);
      d_spread[r] = zr;
    }
  }
  std::vector<Eigen::ArrayXd> p(T * J);
  Eigen::ArrayXd like = Eigen::ArrayXd::Ones(D), top(D), total(D);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t n = first + t;
    top.setConstant(-INFINITY);
    for (std::size_t j = 0; j < J; ++j) {
      if (!d_.available[n * J + j]) continue;
      const auto row = d_.x.row(static_cast<Eigen::Index>(n * J + j));
      Eigen::ArrayXd& v = p[t * J + j];
      v = Eigen::ArrayXd::Constant(D, row.dot(fixed));
      for (std::size_t r = 0; r < dims; ++r)
        if (const double x = row(static_cast<Eigen::Index>(random_[r].mean)); x != 0.0) v += x * beta[r];
      top = top.max(v);
    }
    total.setZero();
    for (std::size_t j = 0; j < J; ++j) {
      if (!d_.available[n * J + j]) continue;
      p[t * J + j] = (p[t * J + j] - top).exp();
      total += p[t * J + j];
    }
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[n * J + j]) p[t * J + j] /= total;
    like *= p[t * J + static_cast<std::size_t>(d_.chosen[n])];
  }
  const Eigen::Index m = w.cols();
  if (marginal) {
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(T * J), m);
    for (std::size_t k = 0; k < T * J; ++k)
      if (p[k].size() > 0) out.row(static_cast<Eigen::Index>(k)) = p[k].matrix().transpose() * w;
    return out;
  }
  // Row 0: the integral of prod_t P_it; rows 1..K: of its gradient, sum_t (x_tc - sum_j P_tj x_tj) per
  // unit of each coefficient, times the coefficient's derivative in theta.
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(1 + K, m);
  const auto gradient_rows = [&](const Eigen::MatrixXd& lw, const Eigen::RowVectorXd& s, Eigen::Index k) {
    Eigen::RowVectorXd g = Eigen::RowVectorXd::Zero(m);
    for (std::size_t t = 0; t < T; ++t) {
      const std::size_t n = first + t;
      g += d_.x(static_cast<Eigen::Index>(n * J + static_cast<std::size_t>(d_.chosen[n])), k) * s;
      for (std::size_t j = 0; j < J; ++j)
        if (d_.available[n * J + j])
          if (const double x = d_.x(static_cast<Eigen::Index>(n * J + j), k); x != 0.0)
            g -= x * (p[t * J + j].matrix().transpose() * lw);
    }
    return g;
  };
  const Eigen::MatrixXd lw = w.array().colwise() * like;
  const Eigen::RowVectorXd s = lw.colwise().sum();
  out.row(0) = s;
  for (Eigen::Index k = 0; k < K; ++k) {
    if (!in_utility_[static_cast<std::size_t>(k)]) continue;
    out.row(1 + k) = gradient_rows(lw, s, k);
  }
  for (std::size_t r = 0; r < dims; ++r) {
    const auto k = static_cast<Eigen::Index>(random_[r].mean);
    const Eigen::MatrixXd lw_mean = lw.array().colwise() * d_mean[r];
    const Eigen::MatrixXd lw_spread = lw.array().colwise() * d_spread[r];
    out.row(1 + k) = gradient_rows(lw_mean, lw_mean.colwise().sum(), k);
    out.row(1 + static_cast<Eigen::Index>(random_[r].spread)) += gradient_rows(lw_spread, lw_spread.colwise().sum(), k);
  }
  return out;
}

Eigen::VectorXd MixedLikelihood::integrate(std::size_t i, const Eigen::VectorXd& theta, bool marginal,
                                           std::size_t* boxes) const {
  const std::size_t dims = random_.size();
  if (integration_.method == IntegrationMethod::simulation) {
    const Eigen::ArrayXXd z = draws_.middleRows(static_cast<Eigen::Index>(i * dims), static_cast<Eigen::Index>(dims));
    const Eigen::MatrixXd w = Eigen::MatrixXd::Constant(z.cols(), 1, 1.0 / static_cast<double>(z.cols()));
    return kernel(i, theta, z, w, marginal).col(0);
  }
  const Rule& g = rule();
  const std::size_t points = dims == 1 ? 15 : 225;
  // The rule on a box: Kronrod and Gauss estimates, the difference as the error.
  const auto apply = [&](Box& b) {
    Eigen::ArrayXXd z(static_cast<Eigen::Index>(dims), static_cast<Eigen::Index>(points));
    Eigen::MatrixXd w(static_cast<Eigen::Index>(points), 2);
    for (std::size_t q = 0; q < points; ++q) {
      double wk = 1.0, wg = 1.0;
      for (std::size_t r = 0; r < dims; ++r) {
        const std::size_t a = r == 0 ? q % 15 : q / 15;
        const double half = 0.5 * (b.high[r] - b.low[r]), t = 0.5 * (b.high[r] + b.low[r]) + half * g.node[a];
        double zr = t, density = 0.5;  // uniform on [-1, 1]
        if (random_[r].distribution != Distribution::uniform) {
          zr = t / (1.0 - t * t);
          density = std::exp(-0.5 * zr * zr) / std::sqrt(2.0 * M_PI) * (1.0 + t * t) / ((1.0 - t * t) * (1.0 - t * t));
        }
        z(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(q)) = zr;
        wk *= half * g.kronrod[a] * density;
        wg *= half * g.gauss[a] * density;
      }
      w(static_cast<Eigen::Index>(q), 0) = wk;
      w(static_cast<Eigen::Index>(q), 1) = wg;
    }
    const Eigen::MatrixXd both = kernel(i, theta, z, w, marginal);
    b.estimate = both.col(0);
    b.error = (both.col(0) - both.col(1)).cwiseAbs().sum();
  };
  // Start from 4 boxes per dimension: the likelihood's features are within |z| < 3, t in (-0.75, 0.75).
  std::vector<Box> active;
  const std::array<double, 5> cuts{-1.0, -0.5, 0.0, 0.5, 1.0};
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t c = 0; c < (dims == 2 ? 4u : 1u); ++c) {
      Box b;
      b.low = {cuts[a], cuts[c]};
      b.high = {cuts[a + 1], cuts[c + 1]};
      apply(b);
      active.push_back(std::move(b));
    }
  const auto by_error = [](const Box& a, const Box& b) { return a.error < b.error; };
  std::make_heap(active.begin(), active.end(), by_error);
  Eigen::VectorXd total = Eigen::VectorXd::Zero(active.front().estimate.size());
  double error = 0.0;
  for (const Box& b : active) {
    total += b.estimate;
    error += b.error;
  }
  while (error > integration_.tolerance * total.cwiseAbs().maxCoeff() && active.size() < kMaxBoxes) {
    std::pop_heap(active.begin(), active.end(), by_error);
    Box worst = std::move(active.back());
    active.pop_back();
    total -= worst.estimate;
    error -= worst.error;
    // Bisect along the longer side (in t).
    const std::size_t r = dims == 2 && worst.high[1] - worst.low[1] > worst.high[0] - worst.low[0] ? 1 : 0;
    const double middle = 0.5 * (worst.low[r] + worst.high[r]);
    Box left = worst, right = worst;
    left.high[r] = middle;
    right.low[r] = middle;
    for (Box* b : {&left, &right}) {
      apply(*b);
      total += b->estimate;
      error += b->error;
      active.push_back(std::move(*b));
      std::push_heap(active.begin(), active.end(), by_error);
    }
  }
  if (boxes) *boxes = active.size();
  return total;
}

std::size_t MixedLikelihood::quadrature_boxes(const Eigen::VectorXd& theta, std::size_t individual) const {
  std::size_t boxes = 0;
  integrate(individual, theta, false, &boxes);
  return boxes;
}

Evaluation MixedLikelihood::evaluate(const Eigen::VectorXd& theta, Need need) const {
  const std::size_t I = d_.individuals(), blocks = (I + kBlock - 1) / kBlock;
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  std::vector<double> values(blocks, 0.0);
  Eigen::MatrixXd gradients = Eigen::MatrixXd::Zero(K, static_cast<Eigen::Index>(blocks));
  Evaluation e;
  if (need == Need::scores) e.scores.resize(static_cast<Eigen::Index>(I), K);
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t b) {
        for (std::size_t i = first; i < last; ++i) {
          const Eigen::VectorXd v = integrate(i, theta, false);
          const double w = d_.weight(static_cast<Eigen::Index>(d_.individual_start[i]));
          const Eigen::VectorXd score = w * v.tail(K) / v(0);
          values[b] += w * std::log(v(0));
          gradients.col(static_cast<Eigen::Index>(b)) += score;
          if (need == Need::scores) e.scores.row(static_cast<Eigen::Index>(i)) = score.transpose();
        }
      },
      blocks);
  e.gradient = Eigen::VectorXd::Zero(K);
  for (std::size_t b = 0; b < blocks; ++b) {
    e.value += values[b];
    e.gradient += gradients.col(static_cast<Eigen::Index>(b));
  }
  return e;
}

Eigen::MatrixXd MixedLikelihood::probabilities(const Eigen::VectorXd& theta) const {
  const std::size_t J = d_.alternatives;
  Eigen::MatrixXd p(static_cast<Eigen::Index>(d_.observations()), static_cast<Eigen::Index>(J));
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t) {
        for (std::size_t i = first; i < last; ++i) {
          const Eigen::VectorXd v = integrate(i, theta, true);
          for (std::size_t n = d_.individual_start[i]; n < d_.individual_start[i + 1]; ++n)
            for (std::size_t j = 0; j < J; ++j)
              p(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(j)) =
                  v(static_cast<Eigen::Index>((n - d_.individual_start[i]) * J + j));
        }
      },
      (d_.individuals() + kBlock - 1) / kBlock);
  return p;
}

}  // namespace ergopark::estimate
