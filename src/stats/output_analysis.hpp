#pragma once
// Output analysis of independent replications (Law & Kelton ch. 9-10): each run r gives one observation
// per system (its window mean), runs are independent, and under common random numbers run r of every
// system shares its seed, so differences are taken run by run. Pure functions of their inputs (Student's
// t from Boost.Math); none of them logs or draws.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::stats {

// Student's t quantile t(p, df), p in (0, 1), df > 0 (infinite: the normal's); std::invalid_argument
// otherwise.
double t_quantile(double p, double df);
// P(T > t) for Student's t with df degrees of freedom (t may be infinite, not NaN).
double t_upper_tail(double t, double df);

// Mean and sample standard deviation (n - 1) of x; std 0 for fewer than two values.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};
MeanStd mean_std(std::span<const double> x);

// A two-sided interval for a mean (or a mean difference): mean +- t(1 - (1 - confidence) / 2, df) * se.
// `has_interval` is false (low = high = mean, se 0) with fewer than two observations: no interval can
// be given from one run. Every interval function throws std::invalid_argument for confidence outside (0, 1).
struct Interval {
  std::size_t n = 0;
  double mean = 0.0;
  double std = 0.0;  // of the observations (of the differences, paired)
  double se = 0.0;   // standard error of the mean
  double df = 0.0;
  double low = 0.0, high = 0.0;
  bool has_interval = false;
  double half_width() const { return 0.5 * (high - low); }
  bool excludes_zero() const { return has_interval && (low > 0.0 || high < 0.0); }
};

// The t interval of the mean of x.
Interval mean_interval(std::span<const double> x, double confidence);
// The paired interval of mean(a - b): a[r] and b[r] share run r's seed (same length required).
Interval paired_interval(std::span<const double> a, std::span<const double> b, double confidence);
// Welch's interval of mean(a) - mean(b) for independent samples (Welch-Satterthwaite df). Here n is
// n_a + n_b and std is sqrt(s_a^2 + s_b^2), the spread of one a minus one b; both samples need two values
// for an interval. With s_a = s_b = 0 the df (0 / 0) is taken as n_a + n_b - 2 and the interval is a point.
Interval welch_interval(std::span<const double> a, std::span<const double> b, double confidence);

// Runs needed for a half-width of at most `half_width` at `confidence`, from a pilot's standard deviation
// `std` (FHWA Traffic Analysis Toolbox III; Law & Kelton 9.4.1): the smallest n >= 2 with
// t(1 - (1 - confidence) / 2, n - 1) * std / sqrt(n) <= half_width. Approximate: std is an estimate.
// std 0 gives 2; half_width <= 0 or a count beyond 10^9 gives nullopt; std < 0 throws std::invalid_argument.
std::optional<std::size_t> runs_needed(double std, double half_width, double confidence);

// Kim & Nelson (2001), procedure KN: fully sequential indifference-zone selection of the best of k
// systems on common random numbers. Best is the largest mean, or the smallest with `smallest`.
// Guarantee: P(select the best) >= confidence whenever the best is better than every other by >= delta.
// Use: add the first n0 observations of every system, then one observation of every system still in
// contention per stage, until done(). Screening at r eliminates, at once, every system some other one in
// contention beats by more than W_il(r); at truncation (r = max_i N_i + 1) the best mean of those left
// is selected and the others are not marked eliminated. The constructor throws std::invalid_argument for
// systems < 2, n0 < 2, confidence outside (0, 1) or delta <= 0.
class KimNelson {
 public:
  KimNelson(std::size_t systems, std::size_t n0, double confidence, double delta, bool smallest);

  // Observation number `observations()` of every system in contention (one per system, in system
  // order; values of systems already eliminated are ignored, so a caller may pass them all). Screens once
  // n0 are in. std::invalid_argument unless values.size() == systems and those in contention are finite;
  // std::logic_error once done().
  void add(std::span<const double> values);
  std::size_t observations() const { return r_; }
  bool done() const { return selected_.has_value(); }
  std::size_t selected() const { return *selected_; }  // done() only
  bool in_contention(std::size_t i) const { return !eliminated_at_[i]; }
  // The number of observations at which system i was eliminated (nullopt: never, or not yet).
  std::optional<std::size_t> eliminated_at(std::size_t i) const { return eliminated_at_[i]; }
  // The procedure's parameters: h^2 and the most observations it may take (max_i N_i + 1).
  double h2() const { return h2_; }
  std::optional<std::size_t> max_observations() const { return max_observations_; }  // after n0
  // Observations taken in all, summed over systems (what the procedure spent).
  std::size_t total_observations() const { return total_; }

 private:
  friend std::size_t fixed_design_runs(const KimNelson& kn);  // needs k and n0
  void screen();
  std::size_t k_, n0_;
  double delta_, h2_;
  bool smallest_;
  std::size_t r_ = 0, total_ = 0;
  std::vector<std::vector<double>> x_;  // x_[i][r] of the first stage, negated when smallest (for S^2_il)
  std::vector<double> sum_;             // of all of system i's observations (negated likewise): its mean
  std::vector<double> s2_;              // S^2_il, k x k
  std::vector<std::optional<std::size_t>> eliminated_at_;
  std::optional<std::size_t> selected_, max_observations_;
};

// Runs in all that the fixed design with KN's guarantee spends: every system run to KN's truncation
// point, k * max(n0, max_il floor(h^2 S^2_il / delta^2) + 1), from the first stage's variances; what KN's
// elimination saves is measured against it. std::logic_error before the first stage is in.
std::size_t fixed_design_runs(const KimNelson& kn);

// Two one-sided tests (Schuirmann 1987): is |mean difference| < tolerance? p is the larger of the two
// one-sided p-values; equivalent at level alpha when p <= alpha, which is the (1 - 2 alpha) interval
// lying inside (-tolerance, tolerance).
double tost_p_value(const Interval& difference, double tolerance);
// The test that the difference is beyond the tolerance (H0: |d| <= tolerance): its p-value at H0's
// worst case, a true difference of +-tolerance (both tails, so that a tolerance near 0 still gives a
// test of level alpha: the two-sided test of d = 0).
double beyond_tolerance_p_value(const Interval& difference, double tolerance);
// Holm (1979): which hypotheses of these p-values are rejected with family-wise error alpha (step-down;
// equal p-values keep their order). std::invalid_argument for a p-value outside [0, 1] or NaN.
std::vector<bool> holm_reject(std::span<const double> p_values, double alpha);

}  // namespace ergopark::stats
