#include "stats/output_analysis.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ergopark::stats {
namespace {

void check_confidence(double confidence, const char* where) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument(std::string(where) + ": confidence must be in (0, 1)");
}

// The two-sided quantile's probability, 1 - alpha / 2.
double two_sided(double confidence) { return 1.0 - 0.5 * (1.0 - confidence); }

// mean +- t * se; a zero se (every observation alike) gives a point, and no t is needed for it.
Interval interval_of(std::size_t n, double mean, double std, double se, double df, double confidence) {
  Interval out;
  out.n = n;
  out.mean = mean;
  out.std = std;
  out.se = se;
  out.df = df;
  const double half = se > 0.0 ? t_quantile(two_sided(confidence), df) * se : 0.0;
  out.low = mean - half;
  out.high = mean + half;
  out.has_interval = true;
  return out;
}

Interval no_interval(std::size_t n, double mean) {
  Interval out;
  out.n = n;
  out.mean = out.low = out.high = mean;
  return out;
}

// N_il's cap: far beyond any run count, exact in a double and clear of size_t's overflow (k * (N + 1)).
constexpr double kMaxBound = 0x1p52;

}  // namespace

double t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("t_quantile: p must be in (0, 1)");
  if (!(df > 0.0)) throw std::invalid_argument("t_quantile: df must be > 0");
  if (std::isinf(df)) return boost::math::quantile(boost::math::normal_distribution<double>(), p);
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

double t_upper_tail(double t, double df) {
  if (std::isnan(t)) throw std::invalid_argument("t_upper_tail: t is NaN");
  if (!(df > 0.0)) throw std::invalid_argument("t_upper_tail: df must be > 0");
  if (std::isinf(t)) return t > 0.0 ? 0.0 : 1.0;
  if (std::isinf(df)) return boost::math::cdf(boost::math::complement(boost::math::normal_distribution<double>(), t));
  // The complement, not 1 - cdf: small tails keep their digits.
  return boost::math::cdf(boost::math::complement(boost::math::students_t_distribution<double>(df), t));
}

MeanStd mean_std(std::span<const double> x) {
  MeanStd out;
  if (x.empty()) return out;
  const double n = static_cast<double>(x.size());
  out.mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
  if (x.size() < 2) return out;
  // Two passes: a large common offset (a window mean of ~1e6) does not cancel the spread away.
  double squares = 0.0;
  for (const double v : x) squares += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(squares / (n - 1.0));
  return out;
}

Interval mean_interval(std::span<const double> x, double confidence) {
  check_confidence(confidence, "mean_interval");
  const MeanStd m = mean_std(x);
  if (x.size() < 2) return no_interval(x.size(), m.mean);
  const double n = static_cast<double>(x.size());
  return interval_of(x.size(), m.mean, m.std, m.std / std::sqrt(n), n - 1.0, confidence);
}

Interval paired_interval(std::span<const double> a, std::span<const double> b, double confidence) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_interval: a and b differ in length");
  std::vector<double> d(a.size());
  for (std::size_t r = 0; r < a.size(); ++r) d[r] = a[r] - b[r];
  return mean_interval(d, confidence);
}

Interval welch_interval(std::span<const double> a, std::span<const double> b, double confidence) {
  check_confidence(confidence, "welch_interval");
  const MeanStd ma = mean_std(a), mb = mean_std(b);
  const std::size_t n = a.size() + b.size();
  if (a.size() < 2 || b.size() < 2) return no_interval(n, ma.mean - mb.mean);
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  const double va = ma.std * ma.std / na, vb = mb.std * mb.std / nb;  // squared standard errors
  const double se2 = va + vb;
  const double df = se2 > 0.0 ? se2 * se2 / (va * va / (na - 1.0) + vb * vb / (nb - 1.0)) : na + nb - 2.0;
  return interval_of(n, ma.mean - mb.mean, std::hypot(ma.std, mb.std), std::sqrt(se2), df, confidence);
}

std::optional<std::size_t> runs_needed(double std, double half_width, double confidence) {
  check_confidence(confidence, "runs_needed");
  if (!(std >= 0.0)) throw std::invalid_argument("runs_needed: std must be >= 0");
  if (!(half_width > 0.0)) return std::nullopt;
  if (std == 0.0) return 2;
  constexpr std::size_t kCap = 1'000'000'000;
  const double p = two_sided(confidence), ratio = std / half_width;
  const auto precise = [&](std::size_t n) {
    const double nd = static_cast<double>(n);
    return t_quantile(p, nd - 1.0) * std / std::sqrt(nd) <= half_width;
  };
  if (precise(2)) return 2;
  if (!precise(kCap)) return std::nullopt;
  // t * s / sqrt(n) falls strictly with n, so the answer is where precise() turns true: bisect with
  // precise(lo) false and precise(hi) true. Two bounds make the bracket a few runs wide: t(., n - 1) > z
  // gives n >= (z s / H)^2, and t(., n - 1) <= t(., m - 1) for n >= m makes (t(., m - 1) s / H)^2 precise
  // when it is >= m. Each is checked, not trusted, so rounding cannot break the bracket.
  const auto count = [&](double n) {
    if (!(n < static_cast<double>(kCap))) return kCap;
    return std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(n)));
  };
  std::size_t lo = 2, hi = kCap;
  const double z = boost::math::quantile(boost::math::normal_distribution<double>(), p);
  if (const std::size_t below = count(z * ratio * z * ratio) - 1; below > lo && below < hi) {
    if (precise(below))
      hi = below;
    else
      lo = below;
  }
  const double t = t_quantile(p, static_cast<double>(lo));  // that of n = lo + 1
  if (const std::size_t above = count(t * ratio * t * ratio); above > lo && above < hi && precise(above)) hi = above;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (precise(mid) ? hi : lo) = mid;
  }
  return hi;
}

KimNelson::KimNelson(std::size_t systems, std::size_t n0, double confidence, double delta, bool smallest)
    : k_(systems),
      n0_(n0),
      delta_(delta),
      h2_(0.0),
      smallest_(smallest),
      x_(systems),
      sum_(systems, 0.0),
      s2_(systems * systems, 0.0),
      eliminated_at_(systems) {
  if (systems < 2) throw std::invalid_argument("KimNelson: needs at least two systems");
  if (n0 < 2) throw std::invalid_argument("KimNelson: n0 must be >= 2");
  check_confidence(confidence, "KimNelson");
  if (!(delta > 0.0)) throw std::invalid_argument("KimNelson: delta must be > 0");
  // Kim & Nelson (2001), eq. for eta; with 2 alpha / (k - 1) >= 1 (k = 2, confidence <= 1/2) it is <= 0:
  // no screening is needed and the first stage's best is selected.
  const double alpha = 1.0 - confidence;
  const double eta =
      0.5 * (std::pow(2.0 * alpha / static_cast<double>(k_ - 1), -2.0 / static_cast<double>(n0_ - 1)) - 1.0);
  h2_ = 2.0 * eta * static_cast<double>(n0_ - 1);
}

void KimNelson::add(std::span<const double> values) {
  if (done()) throw std::logic_error("KimNelson::add: a system is already selected");
  if (values.size() != k_) throw std::invalid_argument("KimNelson::add: one value per system expected");
  for (std::size_t i = 0; i < k_; ++i)
    if (in_contention(i) && !std::isfinite(values[i]))
      throw std::invalid_argument("KimNelson::add: a value of a system in contention is not finite");
  ++r_;
  for (std::size_t i = 0; i < k_; ++i) {
    if (!in_contention(i)) continue;
    const double v = smallest_ ? -values[i] : values[i];
    if (r_ <= n0_) x_[i].push_back(v);
    sum_[i] += v;
    ++total_;
  }
  if (r_ < n0_) return;
  if (r_ == n0_) {
    // First stage: the variances of the paired differences and the truncation point.
    double most = 0.0;  // max_il N_il
    const double n = static_cast<double>(n0_);
    for (std::size_t i = 0; i < k_; ++i)
      for (std::size_t l = i + 1; l < k_; ++l) {
        double mean = 0.0;
        for (std::size_t j = 0; j < n0_; ++j) mean += x_[i][j] - x_[l][j];
        mean /= n;
        double squares = 0.0;
        for (std::size_t j = 0; j < n0_; ++j) {
          const double e = x_[i][j] - x_[l][j] - mean;
          squares += e * e;
        }
        const double s2 = squares / (n - 1.0);
        s2_[i * k_ + l] = s2_[l * k_ + i] = s2;
        const double bound = s2 == 0.0 ? 0.0 : h2_ * s2 / (delta_ * delta_);  // 0, not NaN, for h2 = inf
        most = std::max(most, std::min(std::floor(bound), kMaxBound));       // NaN-free: max keeps `most`
      }
    max_observations_ = static_cast<std::size_t>(most) + 1;
  }
  screen();
}

void KimNelson::screen() {
  const double r = static_cast<double>(r_);
  std::vector<double> mean(k_, 0.0);
  for (std::size_t i = 0; i < k_; ++i) mean[i] = sum_[i] / r;
  if (r_ >= *max_observations_) {
    // Truncation (at once when n0 > max N_i): the best mean of those left, the first of equal ones.
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < k_; ++i)
      if (in_contention(i) && (!best || mean[i] > mean[*best])) best = i;
    selected_ = best;
    return;
  }
  // Every system is judged against all those in contention at the start, then the losers leave together.
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < k_; ++i) {
    if (!in_contention(i)) continue;
    for (std::size_t l = 0; l < k_; ++l) {
      if (l == i || !in_contention(l)) continue;
      const double s2 = s2_[i * k_ + l];
      const double bound = s2 == 0.0 ? 0.0 : h2_ * s2 / (delta_ * delta_);
      const double w = std::max(0.0, delta_ / (2.0 * r) * (bound - r));
      if (mean[i] < mean[l] - w) {
        out.push_back(i);
        break;
      }
    }
  }
  for (const std::size_t i : out) eliminated_at_[i] = r_;
  // The best current mean is never beaten, so one system at least is left.
  std::optional<std::size_t> last;
  std::size_t left = 0;
  for (std::size_t i = 0; i < k_; ++i)
    if (in_contention(i)) {
      ++left;
      last = i;
    }
  if (left == 1) selected_ = last;
}

std::size_t fixed_design_runs(const KimNelson& kn) {
  if (!kn.max_observations_) throw std::logic_error("fixed_design_runs: the first stage is not in yet");
  const std::size_t per_system = std::max(kn.n0_, *kn.max_observations_);
  if (per_system > std::numeric_limits<std::size_t>::max() / kn.k_) return std::numeric_limits<std::size_t>::max();
  return kn.k_ * per_system;
}

double tost_p_value(const Interval& difference, double tolerance) {
  const double d = difference.mean, se = difference.se;
  if (!difference.has_interval || !(se > 0.0)) return std::abs(d) < tolerance ? 0.0 : 1.0;
  // H0: d <= -tolerance, rejected for large (d + tolerance) / se; H0: d >= tolerance, for large (tolerance - d) / se.
  return std::max(t_upper_tail((d + tolerance) / se, difference.df), t_upper_tail((tolerance - d) / se, difference.df));
}

double beyond_tolerance_p_value(const Interval& difference, double tolerance) {
  const double d = std::abs(difference.mean), se = difference.se;
  if (!difference.has_interval || !(se > 0.0)) return d > tolerance ? 0.0 : 1.0;
  // The worst case of H0 is a true difference of +-tolerance: there an estimate as far out arises on
  // its side, or (with a small tolerance against se) on the other; the one tail alone would reject a
  // true 0 with probability 2 alpha as the tolerance goes to 0.
  return std::min(1.0, t_upper_tail((d - tolerance) / se, difference.df) +
                           t_upper_tail((d + tolerance) / se, difference.df));
}

std::vector<bool> holm_reject(std::span<const double> p_values, double alpha) {
  for (const double p : p_values)
    if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("holm_reject: p-values must be in [0, 1]");
  const std::size_t m = p_values.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<bool> reject(m, false);
  for (std::size_t rank = 0; rank < m; ++rank) {
    if (!(p_values[order[rank]] <= alpha / static_cast<double>(m - rank))) break;
    reject[order[rank]] = true;
  }
  return reject;
}

}  // namespace ergopark::stats
