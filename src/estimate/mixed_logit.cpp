#include "estimate/mixed_logit.hpp"

#include "io/threads.hpp"
#include "random/random.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include <sys/mman.h>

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

// The draws are hundreds of MB written once: on 2 MB pages (where the kernel offers them on request, as
// Debian's does) their first touch faults 512 times less often; perf put a third of the draws' making
// in page faults on 4 kB pages.
void advise_huge_pages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kPage = std::uintptr_t{2} << 20;
  const auto at = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (at + kPage - 1) & ~(kPage - 1), end = (at + bytes) & ~(kPage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);  // a hint: failure is harmless
}

struct Box {
  std::array<double, 2> low{}, high{};
  Eigen::VectorXd estimate;
  double error = 0.0;
};

}  // namespace

// Wichura's AS 241 (PPND16, Applied Statistics 37, 1988): rational approximations in q = u - 1/2 near
// the centre and in sqrt(-log(min(u, 1 - u))) in the tails, relative error about 1e-16; Boost.Math's
// quantile agrees to a few ulps (tests) at a tenth of the cost, which matters for 10^8 draws.
double normal_quantile(double u) {
  const double q = u - 0.5;
  if (std::abs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q *
           (((((((2509.0809287301226727 * r + 33430.575583588128105) * r + 67265.770927008700853) * r +
                45921.953931549871457) * r + 13731.693765509461125) * r + 1971.5909503065514427) * r +
             133.14166789178437745) * r + 3.387132872796366608) /
           (((((((5226.495278852854561 * r + 28729.085735721942674) * r + 39307.89580009271061) * r +
                21213.794301586595867) * r + 5394.1960214247511077) * r + 687.1870074920579083) * r +
             42.313330701600911252) * r + 1.0);
  }
  double r = std::sqrt(-std::log(q < 0.0 ? u : 1.0 - u)), value;
  if (r <= 5.0) {
    r -= 1.6;
    value = (((((((7.7454501427834140764e-4 * r + 0.0227238449892691845833) * r + 0.24178072517745061177) * r +
                 1.27045825245236838258) * r + 3.64784832476320460504) * r + 5.7694972214606914055) * r +
              4.6303378461565452959) * r + 1.42343711074968357734) /
            (((((((1.05075007164441684324e-9 * r + 5.475938084995344946e-4) * r + 0.0151986665636164571966) * r +
                 0.14810397642748007459) * r + 0.68976733498510000455) * r + 1.6763848301838038494) * r +
              2.05319162663775882187) * r + 1.0);
  } else {
    r -= 5.0;
    value = (((((((2.01033439929228813265e-7 * r + 2.71155556874348757815e-5) * r + 0.0012426609473880784386) * r +
                 0.026532189526576123093) * r + 0.29656057182850489123) * r + 1.7848265399172913358) * r +
              5.4637849111641143699) * r + 6.6579046435011037772) /
            (((((((2.04426310338993978564e-15 * r + 1.4215117583164458887e-7) * r + 1.8463183175100546818e-5) * r +
                 7.868691311456132591e-4) * r + 0.0148753612908506148525) * r + 0.13692988092273580531) * r +
              0.59983220655588793769) * r + 1.0);
  }
  return q < 0.0 ? -value : value;
}

double van_der_corput(std::uint64_t n, unsigned base) {
  double value = 0.0, scale = 1.0 / base;
  for (; n > 0; n /= base, scale /= base) value += static_cast<double>(n % base) * scale;
  return value;
}

Eigen::ArrayXd halton_points(std::uint64_t first, std::size_t count, unsigned base) {
  // n's digits d_j (least significant first) and the integer sum_j d_j base^(M - 1 - j) with M digits
  // enough for the last point: the radical inverse is that integer over base^M, and adding 1 to n
  // changes a digit or carries, amortised O(1) integer operations against a division per digit.
  const std::uint64_t last = first + count;
  std::vector<std::uint64_t> weight;  // base^(M - 1 - j), filled from j = M - 1 down
  std::uint64_t whole = 1;
  while (whole <= last) whole *= base;
  for (std::uint64_t p = whole / base; p > 0; p /= base) weight.push_back(p);
  std::vector<unsigned> digit(weight.size(), 0);
  std::uint64_t reversed = 0;
  for (std::uint64_t n = first, j = 0; n > 0; n /= base, ++j) {
    digit[j] = static_cast<unsigned>(n % base);
    reversed += digit[j] * weight[j];
  }
  const double scale = 1.0 / static_cast<double>(whole);
  Eigen::ArrayXd u(static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    u(static_cast<Eigen::Index>(k)) = static_cast<double>(reversed) * scale;
    std::size_t j = 0;
    for (; digit[j] + 1 == base; ++j) {
      reversed -= digit[j] * weight[j];
      digit[j] = 0;
    }
    ++digit[j];
    reversed += weight[j];
  }
  return u;
}

Eigen::ArrayXd mlhs(std::size_t R, std::uint64_t seed, std::size_t individual, std::size_t dimension) {
  random::Rng rng = random::make_rng(seed, individual, dimension);
  const double xi = random::uniform01(rng);
  Eigen::ArrayXd u(static_cast<Eigen::Index>(R));
  for (std::size_t k = 0; k < R; ++k) u(static_cast<Eigen::Index>(k)) = (static_cast<double>(k) + xi) / static_cast<double>(R);
  std::shuffle(u.begin(), u.end(), rng);
  return u;
}

MixedLikelihood::MixedLikelihood(const ModelSpec& model, const Design& design, const Integration& integration,
                                 std::size_t threads)
    : d_(design), integration_(integration), threads_(std::max<std::size_t>(1, threads)),
      random_(model.random) {
  if (random_.empty()) throw std::invalid_argument("a mixed logit needs a random coefficient");
  if (random_.size() > std::size(kPrimes)) throw std::invalid_argument("at most 16 random coefficients");
  if (integration_.method != IntegrationMethod::simulation) return;
  const std::size_t dims = random_.size(), R = integration_.draws, I = d_.individuals();
  draws_.resize(static_cast<Eigen::Index>(R), static_cast<Eigen::Index>(I * dims));
  advise_huge_pages(draws_.data(), static_cast<std::size_t>(draws_.size()) * sizeof(double));
  std::vector<double> shift(dims);
  for (std::size_t r = 0; r < dims; ++r)
    shift[r] = static_cast<double>(random::mix64(integration_.seed ^ random::mix64(r + 1)) >> 11) * 0x1.0p-53;
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t) {
        for (std::size_t i = first; i < last; ++i)
          for (std::size_t r = 0; r < dims; ++r) {
            auto column = draws_.col(static_cast<Eigen::Index>(i * dims + r));
            if (integration_.sequence == Sequence::mlhs) {
              column = mlhs(R, integration_.seed, i, r);
            } else {
              column = halton_points(i * R + 1, R, kPrimes[r]) + shift[r];
              column = (column >= 1.0).select(column - 1.0, column);
            }
            column = column.cwiseMax(0x1.0p-53).cwiseMin(1.0 - 0x1.0p-53);
            if (random_[r].distribution == Distribution::uniform)
              column = 2.0 * column - 1.0;
            else
              column = column.unaryExpr(&normal_quantile);
          }
      },
      (I + kBlock - 1) / kBlock);
}

std::string MixedLikelihood::describe() const {
  if (integration_.method == IntegrationMethod::simulation)
    return fmt::format("simulation: {} {} draws per individual (seed {})", integration_.draws,
                       integration_.sequence == Sequence::mlhs ? "MLHS" : "Halton", integration_.seed);
  return fmt::format("adaptive Gauss-Kronrod (7, 15) quadrature, relative tolerance {:.0e}", integration_.tolerance);
}

void MixedLikelihood::for_blocks(const std::function<void(std::size_t, std::size_t, std::size_t)>& work,
                                 std::size_t blocks) const {
  const std::size_t I = d_.individuals();
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t b; (b = next.fetch_add(1)) < blocks;) work(b * kBlock, std::min(I, (b + 1) * kBlock), b);
  };
  io::run_on_threads(std::min(threads_, blocks), worker);
}

Eigen::MatrixXd MixedLikelihood::kernel(std::size_t i, const Eigen::VectorXd& theta, const Eigen::Ref<const Eigen::ArrayXXd>& z,
                                        const Eigen::MatrixXd& w, Moments moments) const {
  const std::size_t J = d_.alternatives, dims = random_.size();
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  const Eigen::Index D = z.rows(), A = static_cast<Eigen::Index>(1 + 2 * dims);
  const std::size_t first = d_.individual_start[i], T = d_.individual_start[i + 1] - first;
  const auto n = static_cast<Eigen::Index>(1 + T * J);
  // phi: the derivatives of the coefficients at each point in their mean and spread (columns 1 + 2r,
  // 2 + 2r), after a column of ones.
  Eigen::ArrayXXd beta(D, static_cast<Eigen::Index>(dims)), phi(D, A);
  phi.col(0).setOnes();
  Eigen::VectorXd fixed = theta;
  for (std::size_t r = 0; r < dims; ++r) {
    const RandomCoefficient& c = random_[r];
    const auto rr = static_cast<Eigen::Index>(r);
    const double mean = theta(static_cast<Eigen::Index>(c.mean)), spread = theta(static_cast<Eigen::Index>(c.spread));
    fixed(static_cast<Eigen::Index>(c.mean)) = 0.0;
    if (c.distribution == Distribution::lognormal) {
      beta.col(rr) = (mean + spread * z.col(rr)).exp();
      phi.col(1 + 2 * rr) = beta.col(rr);
      phi.col(2 + 2 * rr) = beta.col(rr) * z.col(rr);
    } else {
      beta.col(rr) = mean + spread * z.col(rr);
      phi.col(1 + 2 * rr).setOnes();
      phi.col(2 + 2 * rr) = z.col(rr);
    }
  }
  // q: a column of ones, then each observation's probabilities P_tj (0 where unavailable); like: the
  // product of the chosen ones.
  Eigen::ArrayXXd q = Eigen::ArrayXXd::Zero(D, n);
  q.col(0).setOnes();
  Eigen::ArrayXd like = Eigen::ArrayXd::Ones(D), top(D), total(D);
  for (std::size_t t = 0; t < T; ++t) {
    const std::size_t obs = first + t;
    const auto column = [&](std::size_t j) { return q.col(static_cast<Eigen::Index>(1 + t * J + j)); };
    top.setConstant(-INFINITY);
    for (std::size_t j = 0; j < J; ++j) {
      if (!d_.available[obs * J + j]) continue;
      const auto row = d_.x.row(static_cast<Eigen::Index>(obs * J + j));
      auto v = column(j);
      v.setConstant(row.dot(fixed));
      for (std::size_t r = 0; r < dims; ++r)
        if (const double x = row(static_cast<Eigen::Index>(random_[r].mean)); x != 0.0) v += x * beta.col(static_cast<Eigen::Index>(r));
      top = top.max(v);
    }
    total.setZero();
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[obs * J + j]) {
        column(j) = (column(j) - top).exp();
        total += column(j);
      }
    total = total.inverse();
    for (std::size_t j = 0; j < J; ++j)
      if (d_.available[obs * J + j]) column(j) *= total;
    like *= column(static_cast<std::size_t>(d_.chosen[obs]));
  }
  const Eigen::Index m = w.cols();
  if (moments == Moments::marginal) return q.rightCols(n - 1).matrix().transpose() * w;
  // The gradient of log L at a point is Jac^T b^T q_d: b's row 0 the chosen alternatives' regressors
  // summed, then -x_tj, and Jac the coefficients' Jacobian in theta, phi_a(d) E_a summed over a (E_0 the
  // identity without the means' rows; E_{1+2r} moves row mean_r to mean_r, E_{2+2r} to spread_r). So the
  // integrals are those of phi_a phi_b q q^T, weighted by w L, mapped by b and the E_a.
  Eigen::MatrixXd b(n, K);
  b.row(0).setZero();
  for (std::size_t t = 0; t < T; ++t) b.row(0) += d_.x.row(static_cast<Eigen::Index>((first + t) * J + static_cast<std::size_t>(d_.chosen[first + t])));
  b.bottomRows(n - 1) = -d_.x.middleRows(static_cast<Eigen::Index>(first * J), n - 1);
  const bool hessian = moments == Moments::hessian;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(1 + K + (hessian ? K * K : 0), m);
  // hessian: q_k phi_a in column slot(a) n + k, a column of phi equal to an earlier one (a normal's or
  // uniform's d beta / d mean = 1) sharing its slot, which halves the products for one such coefficient;
  // and the slots' b E_a^T summed (the rows of slot s: s n + k), so that the Hessian's integral is
  // bs^T M bs - sum_t (the logit's part) with M the moments of the slots.
  Eigen::MatrixXd qphi, bs;
  std::vector<Eigen::Index> slot(static_cast<std::size_t>(A));
  Eigen::Index slots = 0;
  if (hessian) {
    qphi.resize(D, n * A);
    bs = Eigen::MatrixXd::Zero(n * A, K);
    for (Eigen::Index a = 0; a < A; ++a) {
      Eigen::Index same = 0;
      while (same < a && !(phi.col(same) == phi.col(a)).all()) ++same;
      if (same < a) {
        slot[static_cast<std::size_t>(a)] = slot[static_cast<std::size_t>(same)];
      } else {
        slot[static_cast<std::size_t>(a)] = slots;
        qphi.middleCols(slots++ * n, n) = (q.colwise() * phi.col(a)).matrix();
      }
      auto rows = bs.middleRows(slot[static_cast<std::size_t>(a)] * n, n);
      if (a == 0) {
        rows += b;
        for (const RandomCoefficient& c : random_) rows.col(static_cast<Eigen::Index>(c.mean)) -= b.col(static_cast<Eigen::Index>(c.mean));
      } else {
        const RandomCoefficient& c = random_[static_cast<std::size_t>((a - 1) / 2)];
        rows.col(static_cast<Eigen::Index>(a % 2 == 1 ? c.mean : c.spread)) += b.col(static_cast<Eigen::Index>(c.mean));
      }
    }
    qphi.conservativeResize(D, n * slots);
    bs.conservativeResize(n * slots, K);
  }
  for (Eigen::Index c = 0; c < m; ++c) {
    const Eigen::ArrayXd omega = w.col(c).array() * like;
    // The sums over points of omega phi_a q_k (k, a): the likelihood and, by E_a b^T, the gradient.
    const Eigen::MatrixXd first_moments = q.matrix().transpose() * (phi.colwise() * omega).matrix();
    const Eigen::MatrixXd bm = b.transpose() * first_moments;  // K x A
    out(0, c) = first_moments(0, 0);
    auto gradient = out.col(c).segment(1, K);
    gradient = bm.col(0);
    for (std::size_t r = 0; r < dims; ++r) {
      const auto mean = static_cast<Eigen::Index>(random_[r].mean), rr = static_cast<Eigen::Index>(r);
      gradient(mean) = bm(mean, 1 + 2 * rr);
      gradient(static_cast<Eigen::Index>(random_[r].spread)) += bm(mean, 2 + 2 * rr);
    }
    // The Hessian for the first weight column only: quadrature's second (Gauss) serves the error
    // estimate, which is the value's and the gradient's.
    if (!hessian || c > 0) continue;
    // The sums of omega phi_a phi_b q_k q_l by slots: g g^T's integral, and each observation's logit
    // Hessian -b_t^T (diag(sum omega P_t) - sum omega P_t P_t^T) b_t, per pair of slots.
    const Eigen::MatrixXd all = qphi.transpose() * (qphi.array().colwise() * omega).matrix();
    Eigen::Map<Eigen::MatrixXd> h(out.col(c).data() + 1 + K, K, K);
    h = bs.transpose() * all * bs;
    const auto JJ = static_cast<Eigen::Index>(J);
    Eigen::MatrixXd logit(JJ * slots, JJ * slots), bt(JJ * slots, K);
    for (std::size_t t = 0; t < T; ++t) {
      const auto at = static_cast<Eigen::Index>(1 + t * J);
      for (Eigen::Index u = 0; u < slots; ++u) {
        bt.middleRows(u * JJ, JJ) = bs.middleRows(u * n + at, JJ);
        for (Eigen::Index v = 0; v < slots; ++v) {
          auto block = logit.block(u * JJ, v * JJ, JJ, JJ);
          block = -all.block(u * n + at, v * n + at, JJ, JJ);
          block.diagonal() += all.block(u * n, v * n + at, 1, JJ).transpose();
        }
      }
      h -= bt.transpose() * logit * bt;
    }
    // A lognormal's second derivatives: d2 beta / d mean2 = beta, / d mean d spread = beta z,
    // / d spread2 = beta z^2, times the gradient of log L in beta.
    for (std::size_t r = 0; r < dims; ++r) {
      const RandomCoefficient& rc = random_[r];
      if (rc.distribution != Distribution::lognormal) continue;
      const auto mean = static_cast<Eigen::Index>(rc.mean), spread = static_cast<Eigen::Index>(rc.spread);
      const auto rr = static_cast<Eigen::Index>(r);
      const double z2 = b.col(mean).dot(q.matrix().transpose() * (omega * phi.col(2 + 2 * rr) * z.col(rr)).matrix());
      h(mean, mean) += bm(mean, 1 + 2 * rr);
      h(mean, spread) += bm(mean, 2 + 2 * rr);
      h(spread, mean) += bm(mean, 2 + 2 * rr);
      h(spread, spread) += z2;
    }
  }
  return out;
}

Eigen::VectorXd MixedLikelihood::integrate(std::size_t i, const Eigen::VectorXd& theta, Moments moments,
                                           std::size_t* boxes) const {
  const std::size_t dims = random_.size();
  if (integration_.method == IntegrationMethod::simulation) {
    const auto R = static_cast<Eigen::Index>(integration_.draws);
    return kernel(i, theta, draws_.middleCols(static_cast<Eigen::Index>(i * dims), static_cast<Eigen::Index>(dims)),
                  Eigen::MatrixXd::Constant(R, 1, 1.0 / static_cast<double>(R)), moments)
        .col(0);
  }
  const Rule& g = rule();
  const std::size_t points = dims == 1 ? 15 : 225;
  // The error is that of the likelihood and its gradient (or the probabilities), not of the Hessian's
  // rows: the boxes, and so the value, do not depend on whether the Hessian is asked for.
  const auto checked = static_cast<Eigen::Index>(moments == Moments::marginal ? (d_.individual_start[i + 1] - d_.individual_start[i]) * d_.alternatives
                                                                              : 1 + d_.parameters);
  // The rule on a box: Kronrod and Gauss estimates, the difference as the error.
  const auto apply = [&](Box& b) {
    Eigen::ArrayXXd z(static_cast<Eigen::Index>(points), static_cast<Eigen::Index>(dims));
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
          // Far out (|z| > 38) the density underflows and the point adds nothing, but a lognormal's
          // exp(mean + spread z) could overflow there and make 0 times infinity.
          if (density == 0.0) zr = 0.0;
        }
        z(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(r)) = zr;
        wk *= half * g.kronrod[a] * density;
        wg *= half * g.gauss[a] * density;
      }
      w(static_cast<Eigen::Index>(q), 0) = wk;
      w(static_cast<Eigen::Index>(q), 1) = wg;
    }
    const Eigen::MatrixXd both = kernel(i, theta, z, w, moments);
    b.estimate = both.col(0);
    b.error = (both.col(0) - both.col(1)).head(checked).cwiseAbs().sum();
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
  while (error > integration_.tolerance * total.head(checked).cwiseAbs().maxCoeff() && active.size() < kMaxBoxes) {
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
  integrate(individual, theta, Moments::gradient, &boxes);
  return boxes;
}

Evaluation MixedLikelihood::evaluate(const Eigen::VectorXd& theta, Need need) const {
  const std::size_t I = d_.individuals(), blocks = (I + kBlock - 1) / kBlock;
  const auto K = static_cast<Eigen::Index>(d_.parameters);
  const bool hessian = need == Need::hessian;
  std::vector<double> values(blocks, 0.0);
  Eigen::MatrixXd gradients = Eigen::MatrixXd::Zero(K, static_cast<Eigen::Index>(blocks));
  std::vector<Eigen::MatrixXd> hessians(hessian ? blocks : 0, Eigen::MatrixXd::Zero(K, K));
  Evaluation e;
  if (hessian) e.scores.resize(static_cast<Eigen::Index>(I), K);
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t b) {
        for (std::size_t i = first; i < last; ++i) {
          const Eigen::VectorXd v = integrate(i, theta, hessian ? Moments::hessian : Moments::gradient);
          const double w = d_.weight(static_cast<Eigen::Index>(d_.individual_start[i]));
          const Eigen::VectorXd s = v.segment(1, K) / v(0);  // the gradient of log P_i
          values[b] += w * std::log(v(0));
          gradients.col(static_cast<Eigen::Index>(b)) += w * s;
          if (!hessian) continue;
          e.scores.row(static_cast<Eigen::Index>(i)) = w * s.transpose();
          // d2 log P = (d2 P) / P - s s^T.
          hessians[b] += w * (v.tail(K * K).reshaped(K, K) / v(0) - s * s.transpose());
        }
      },
      blocks);
  e.gradient = Eigen::VectorXd::Zero(K);
  if (hessian) e.hessian = Eigen::MatrixXd::Zero(K, K);
  for (std::size_t b = 0; b < blocks; ++b) {
    e.value += values[b];
    e.gradient += gradients.col(static_cast<Eigen::Index>(b));
    if (hessian) e.hessian += hessians[b];
  }
  if (hessian) e.hessian = 0.5 * (e.hessian + e.hessian.transpose());
  return e;
}

Eigen::MatrixXd MixedLikelihood::probabilities(const Eigen::VectorXd& theta) const {
  const std::size_t J = d_.alternatives;
  Eigen::MatrixXd p(static_cast<Eigen::Index>(d_.observations()), static_cast<Eigen::Index>(J));
  for_blocks(
      [&](std::size_t first, std::size_t last, std::size_t) {
        for (std::size_t i = first; i < last; ++i) {
          const Eigen::VectorXd v = integrate(i, theta, Moments::marginal);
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
