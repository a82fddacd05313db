// Output analysis of replications (stats/output_analysis.hpp): t quantiles against published tables,
// intervals against hand computations, runs needed against brute force, Kim & Nelson's KN against hand-
// worked screenings and its guarantee on synthetic normal data, TOST and Holm against worked examples.
#include "stats/output_analysis.hpp"

#include "random/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

namespace {

namespace stats = ergopark::stats;
using stats::Interval;
using stats::KimNelson;

// Published tables (e.g. Law & Kelton, Table T.1) give four decimals: half a unit of the last one.
constexpr double kTable = 5e-5;

TEST(TQuantile, MatchesPublishedTables) {
  EXPECT_NEAR(stats::t_quantile(0.975, 1), 12.7062, kTable);
  EXPECT_NEAR(stats::t_quantile(0.975, 4), 2.7764, kTable);
  EXPECT_NEAR(stats::t_quantile(0.975, 9), 2.2622, kTable);
  EXPECT_NEAR(stats::t_quantile(0.975, 29), 2.0452, kTable);
  EXPECT_NEAR(stats::t_quantile(0.95, 4), 2.1318, kTable);
  EXPECT_NEAR(stats::t_quantile(0.995, 10), 3.1693, kTable);
  EXPECT_NEAR(stats::t_quantile(0.025, 9), -2.2622, kTable);  // symmetric
  EXPECT_NEAR(stats::t_quantile(0.975, std::numeric_limits<double>::infinity()), 1.9600, kTable);  // the normal
  EXPECT_THROW(stats::t_quantile(0.0, 5), std::invalid_argument);
  EXPECT_THROW(stats::t_quantile(1.0, 5), std::invalid_argument);
  EXPECT_THROW(stats::t_quantile(0.5, 0), std::invalid_argument);
}

TEST(TUpperTail, MatchesClosedForms) {
  // df 1 is Cauchy: P(T > t) = atan(1 / t) / pi for t > 0; df 2: 1/2 - t / (2 sqrt(t^2 + 2)).
  EXPECT_NEAR(stats::t_upper_tail(1.0, 1), 0.25, 1e-14);
  EXPECT_NEAR(stats::t_upper_tail(1.5, 2), 0.5 - 1.5 / (2.0 * std::sqrt(4.25)), 1e-14);
  EXPECT_NEAR(stats::t_upper_tail(-1.5, 2), 0.5 + 1.5 / (2.0 * std::sqrt(4.25)), 1e-14);
  EXPECT_DOUBLE_EQ(stats::t_upper_tail(0.0, 7), 0.5);
  // A far tail keeps its digits (1 - cdf would leave ~1e-16 absolute, here a relative error of 3e-6).
  EXPECT_NEAR(stats::t_upper_tail(1e10, 1) / (std::atan(1e-10) / std::numbers::pi), 1.0, 1e-9);
  EXPECT_NEAR(stats::t_upper_tail(stats::t_quantile(0.975, 9), 9), 0.025, 1e-12);  // round trip
  EXPECT_EQ(stats::t_upper_tail(std::numeric_limits<double>::infinity(), 3), 0.0);
  EXPECT_EQ(stats::t_upper_tail(-std::numeric_limits<double>::infinity(), 3), 1.0);
}

TEST(MeanInterval, MatchesHandComputation) {
  // x = 1..5: mean 3, s^2 = 10 / 4, se = sqrt(2.5 / 5), half-width t(0.975, 4) se = 2.776445 * 0.707107.
  const std::vector<double> x{1, 2, 3, 4, 5};
  const Interval i = stats::mean_interval(x, 0.95);
  EXPECT_TRUE(i.has_interval);
  EXPECT_EQ(i.n, 5U);
  EXPECT_DOUBLE_EQ(i.mean, 3.0);
  EXPECT_NEAR(i.std, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(i.se, std::sqrt(0.5), 1e-12);
  EXPECT_DOUBLE_EQ(i.df, 4.0);
  EXPECT_NEAR(i.half_width(), 1.963243, 1e-6);
  EXPECT_NEAR(i.low, 3.0 - 1.963243, 1e-6);
  EXPECT_NEAR(i.high, 3.0 + 1.963243, 1e-6);
  EXPECT_TRUE(i.excludes_zero());
  EXPECT_FALSE(stats::mean_interval(std::vector<double>{-1, 1, -2, 2}, 0.95).excludes_zero());
  // A large common offset does not swamp the spread (a one-pass sum of squares would lose it).
  const std::vector<double> offset{1e9 + 1, 1e9 + 2, 1e9 + 3, 1e9 + 4, 1e9 + 5};
  EXPECT_NEAR(stats::mean_interval(offset, 0.95).half_width(), 1.963243, 1e-6);
  EXPECT_THROW(stats::mean_interval(x, 1.0), std::invalid_argument);
  EXPECT_THROW(stats::mean_interval(x, 0.0), std::invalid_argument);
}

TEST(MeanInterval, OneRunGivesNoInterval) {
  const Interval one = stats::mean_interval(std::vector<double>{4.2}, 0.95);
  EXPECT_FALSE(one.has_interval);
  EXPECT_EQ(one.n, 1U);
  EXPECT_DOUBLE_EQ(one.mean, 4.2);
  EXPECT_DOUBLE_EQ(one.low, 4.2);
  EXPECT_DOUBLE_EQ(one.high, 4.2);
  EXPECT_EQ(one.se, 0.0);
  EXPECT_FALSE(one.excludes_zero());
  EXPECT_FALSE(stats::mean_interval(std::vector<double>{}, 0.95).has_interval);
  // Alike runs: an interval, of zero width.
  const Interval alike = stats::mean_interval(std::vector<double>{2, 2, 2}, 0.95);
  EXPECT_TRUE(alike.has_interval);
  EXPECT_DOUBLE_EQ(alike.low, 2.0);
  EXPECT_DOUBLE_EQ(alike.high, 2.0);
}

TEST(PairedInterval, MatchesHandComputation) {
  // d = 1, 2, 1, 3: mean 1.75, s^2 = 2.75 / 3, se = s / 2, half-width t(0.975, 3) se = 3.182446 * 0.478714.
  const std::vector<double> a{5, 7, 6, 9}, b{4, 5, 5, 6};
  const Interval i = stats::paired_interval(a, b, 0.95);
  EXPECT_TRUE(i.has_interval);
  EXPECT_DOUBLE_EQ(i.mean, 1.75);
  EXPECT_NEAR(i.std, std::sqrt(2.75 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(i.df, 3.0);
  EXPECT_NEAR(i.half_width(), 1.523480, 1e-6);
  EXPECT_THROW(stats::paired_interval(a, std::vector<double>{1, 2, 3}, 0.95), std::invalid_argument);
}

TEST(WelchInterval, MatchesHandComputation) {
  // s_a^2 / n_a = (5/3) / 4, s_b^2 / n_b = 4 / 3: se^2 = 1.75, Welch-Satterthwaite
  // df = 1.75^2 / ((5/12)^2 / 3 + (4/3)^2 / 2) = 3.234719.
  const std::vector<double> a{1, 2, 3, 4}, b{2, 4, 6};
  const Interval i = stats::welch_interval(a, b, 0.95);
  EXPECT_TRUE(i.has_interval);
  EXPECT_EQ(i.n, 7U);
  EXPECT_DOUBLE_EQ(i.mean, -1.5);
  EXPECT_NEAR(i.se, std::sqrt(1.75), 1e-12);
  EXPECT_NEAR(i.df, 3.234719, 1e-6);
  EXPECT_NEAR(i.std, std::sqrt(5.0 / 3.0 + 4.0), 1e-12);
  EXPECT_NEAR(i.half_width(), stats::t_quantile(0.975, 3.234719) * std::sqrt(1.75), 1e-5);
  // Between the table's df 3 and df 4 half-widths: the fractional df is used, not rounded.
  EXPECT_LT(i.half_width(), 3.1824 * std::sqrt(1.75));
  EXPECT_GT(i.half_width(), 2.7764 * std::sqrt(1.75));
  EXPECT_FALSE(stats::welch_interval(a, std::vector<double>{3}, 0.95).has_interval);
}

TEST(PairedInterval, NarrowerThanWelchUnderCommonRandomNumbers) {
  // Run r of both systems shares a common component of sd 3 (CRN), plus independent noise of sd 1 each:
  // the paired differences have sd sqrt(2), Welch's pooled spread sqrt(10 + 10), so paired is ~3x narrower.
  constexpr std::size_t kRuns = 20;
  std::vector<double> a, b;
  for (std::size_t r = 0; r < kRuns; ++r) {
    auto rng = ergopark::random::make_rng(7, r);
    const double common = 3.0 * ergopark::random::standard_normal(rng);
    a.push_back(common + ergopark::random::standard_normal(rng));
    b.push_back(common + 0.5 + ergopark::random::standard_normal(rng));
  }
  const Interval paired = stats::paired_interval(a, b, 0.95), welch = stats::welch_interval(a, b, 0.95);
  EXPECT_NEAR(paired.mean, welch.mean, 1e-12);  // the same estimate, a different spread
  EXPECT_LT(paired.half_width(), 0.5 * welch.half_width());
}

// The definition itself, n = 2, 3, ...: the reference for runs_needed.
std::size_t runs_by_brute_force(double std, double half_width, double confidence) {
  const double p = 1.0 - 0.5 * (1.0 - confidence);
  for (std::size_t n = 2;; ++n) {
    const double nd = static_cast<double>(n);
    if (stats::t_quantile(p, nd - 1.0) * std / std::sqrt(nd) <= half_width) return n;
  }
}

TEST(RunsNeeded, MatchesBruteForce) {
  // s = H, 95 %: n = 6 gives 2.5706 / sqrt(6) = 1.049 > 1, n = 7 gives 2.4469 / sqrt(7) = 0.925.
  EXPECT_EQ(stats::runs_needed(1.0, 1.0, 0.95), 7U);
  for (const double confidence : {0.8, 0.9, 0.95, 0.99})
    for (const double half_width : {5.0, 2.0, 1.0, 0.7, 0.3, 0.1, 0.05})
      EXPECT_EQ(stats::runs_needed(1.0, half_width, confidence), runs_by_brute_force(1.0, half_width, confidence))
          << "H " << half_width << " confidence " << confidence;
  EXPECT_EQ(stats::runs_needed(0.0, 1.0, 0.95), 2U);
  EXPECT_EQ(stats::runs_needed(1.0, 0.0, 0.95), std::nullopt);
  EXPECT_EQ(stats::runs_needed(1.0, -1.0, 0.95), std::nullopt);
  EXPECT_THROW(stats::runs_needed(-1.0, 1.0, 0.95), std::invalid_argument);
  EXPECT_THROW(stats::runs_needed(1.0, 1.0, 1.0), std::invalid_argument);
}

TEST(RunsNeeded, ExactAndFastForLargeCounts) {
  // (1.96 / 1e-4)^2 = 3.8e8 runs: the answer meets the half-width and one run fewer does not.
  for (const double half_width : {1e-4, 3e-4, 1e-3}) {
    const auto start = std::chrono::steady_clock::now();
    const auto n = stats::runs_needed(1.0, half_width, 0.95);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(n.has_value());
    const auto width = [](std::size_t runs) {
      const double nd = static_cast<double>(runs);
      return stats::t_quantile(0.975, nd - 1.0) / std::sqrt(nd);
    };
    EXPECT_LE(width(*n), half_width);
    EXPECT_GT(width(*n - 1), half_width);
    // t(., n - 1) > z = 1.959963985 makes n >= (z / H)^2; about (z^2 + 1) / 2 = 2.4 above it at large n.
    const double z_bound = std::pow(1.959963984540054 / half_width, 2.0);
    EXPECT_GE(static_cast<double>(*n), z_bound);
    EXPECT_LE(static_cast<double>(*n), z_bound + 4.0);
    EXPECT_LT(seconds, 1.0);  // a bisection of ~30 quantiles, not ~10^8 steps (generous for sanitizers)
  }
  EXPECT_EQ(stats::runs_needed(1.0, 1e-5, 0.95), std::nullopt);  // ~3.8e10 > 10^9
}

TEST(KimNelson, H2MatchesHandComputation) {
  // k = 3, n0 = 10, confidence 0.95: 2 alpha / (k - 1) = 0.05, eta = (0.05^(-2/9) - 1) / 2 = 0.472944,
  // h^2 = 2 eta 9 = 8.512989.
  const KimNelson kn(3, 10, 0.95, 1.0, false);
  EXPECT_NEAR(kn.h2(), 8.512989, 1e-6);
  EXPECT_NEAR(kn.h2(), 2.0 * 0.5 * (std::pow(0.05, -2.0 / 9.0) - 1.0) * 9.0, 1e-12);
  EXPECT_EQ(kn.max_observations(), std::nullopt);
  EXPECT_THROW(stats::fixed_design_runs(kn), std::logic_error);
}

TEST(KimNelson, RejectsBadParameters) {
  EXPECT_THROW(KimNelson(1, 10, 0.95, 1.0, false), std::invalid_argument);
  EXPECT_THROW(KimNelson(3, 1, 0.95, 1.0, false), std::invalid_argument);
  EXPECT_THROW(KimNelson(3, 10, 0.0, 1.0, false), std::invalid_argument);
  EXPECT_THROW(KimNelson(3, 10, 1.0, 1.0, false), std::invalid_argument);
  EXPECT_THROW(KimNelson(3, 10, 0.95, 0.0, false), std::invalid_argument);
  EXPECT_THROW(KimNelson(3, 10, 0.95, -1.0, false), std::invalid_argument);
  KimNelson kn(3, 10, 0.95, 1.0, false);
  EXPECT_THROW(kn.add(std::vector<double>{1, 2}), std::invalid_argument);
  EXPECT_THROW(kn.add(std::vector<double>{1, 2, std::nan("")}), std::invalid_argument);
  EXPECT_EQ(kn.observations(), 0U);  // a rejected call takes nothing in
}

// k = 3, n0 = 2, confidence 0.9, delta 1: eta = (0.1^(-2) - 1) / 2 = 49.5, h^2 = 99. First stage
// (0, 1, -99), (2, 1, -99): S^2_01 = 2 (differences -1, 1), S^2_12 = 0, S^2_02 = 2, so N = 198. At r = 2
// system 2 is beaten by 1 with W_21 = 0 (and by 0: -99 < 1 - W_20 = 1 - 49); 0 and 1 tie at mean 1. Then
// (10, 0): mean_0 - mean_1 = 10 (r - 2) / r against W_01(r) = (198 - r) / (2 r), first exceeded at r = 12
// (21 r > 238).
void hand_screening(bool smallest) {
  const double sign = smallest ? -1.0 : 1.0;
  KimNelson kn(3, 2, 0.9, 1.0, smallest);
  EXPECT_NEAR(kn.h2(), 99.0, 1e-9);
  kn.add(std::vector<double>{sign * 0, sign * 1, sign * -99});
  EXPECT_FALSE(kn.done());
  kn.add(std::vector<double>{sign * 2, sign * 1, sign * -99});
  EXPECT_EQ(kn.max_observations(), 199U);
  EXPECT_EQ(stats::fixed_design_runs(kn), 3U * 199U);
  EXPECT_EQ(kn.eliminated_at(2), 2U);
  EXPECT_FALSE(kn.in_contention(2));
  EXPECT_TRUE(kn.in_contention(0));
  EXPECT_TRUE(kn.in_contention(1));
  for (std::size_t r = 3; r <= 11; ++r) {
    kn.add(std::vector<double>{sign * 10, sign * 0, std::nan("")});  // system 2's value is ignored
    EXPECT_FALSE(kn.done()) << r;
  }
  kn.add(std::vector<double>{sign * 10, sign * 0, std::nan("")});
  ASSERT_TRUE(kn.done());
  EXPECT_EQ(kn.selected(), 0U);
  EXPECT_EQ(kn.observations(), 12U);
  EXPECT_EQ(kn.eliminated_at(1), 12U);
  EXPECT_EQ(kn.eliminated_at(0), std::nullopt);
  EXPECT_EQ(kn.total_observations(), 3U * 2U + 2U * 10U);
  EXPECT_THROW(kn.add(std::vector<double>{0, 0, 0}), std::logic_error);
}

TEST(KimNelson, ScreensAsWorkedByHand) { hand_screening(false); }
TEST(KimNelson, SmallestIsTheMirrorImage) { hand_screening(true); }

TEST(KimNelson, TruncatesAtMaxNPlusOne) {
  // k = 2, n0 = 2, confidence 0.9: h^2 = 24. First stage (1.2, 0), (-0.9, 0): differences 1.2, -0.9,
  // S^2 = 2.205, h^2 S^2 = 52.92, N = 52. With equal values after, mean_0 - mean_1 = 0.3 / r against
  // W(r) = (52.92 - r) / (2 r): never beaten for r <= 52 (0.6 <= 0.92), so the procedure runs to r = 53
  // and selects the larger mean without eliminating the other.
  KimNelson kn(2, 2, 0.9, 1.0, false);
  kn.add(std::vector<double>{1.2, 0.0});
  kn.add(std::vector<double>{-0.9, 0.0});
  EXPECT_EQ(kn.max_observations(), 53U);
  while (!kn.done() && kn.observations() < 100) kn.add(std::vector<double>{7.0, 7.0});
  ASSERT_TRUE(kn.done());
  EXPECT_EQ(kn.observations(), 53U);
  EXPECT_EQ(kn.selected(), 0U);
  EXPECT_EQ(kn.eliminated_at(0), std::nullopt);
  EXPECT_EQ(kn.eliminated_at(1), std::nullopt);
  EXPECT_EQ(kn.total_observations(), 2U * 53U);
  EXPECT_EQ(stats::fixed_design_runs(kn), 2U * 53U);
}

TEST(KimNelson, SelectsAtOnceWithoutVariance) {
  // Differences of spread 1e-9 against delta 0.1: N_il = floor(h^2 1e-18 / 0.01) = 0 < n0.
  for (const bool smallest : {false, true}) {
    KimNelson kn(3, 5, 0.95, 0.1, smallest);
    auto rng = ergopark::random::make_rng(11, 0);
    for (std::size_t r = 0; r < 5; ++r) {
      std::vector<double> values{1.0, 2.0, 1.5};
      for (double& v : values) v += 1e-9 * ergopark::random::standard_normal(rng);
      kn.add(values);
    }
    ASSERT_TRUE(kn.done());
    EXPECT_EQ(kn.selected(), smallest ? 0U : 1U);
    EXPECT_EQ(kn.max_observations(), 1U);
    EXPECT_EQ(kn.total_observations(), 15U);
    EXPECT_EQ(stats::fixed_design_runs(kn), 15U);  // n0 each: the first stage is spent either way
  }
  KimNelson alike(2, 3, 0.95, 0.1, false);  // exactly no variance
  for (std::size_t r = 0; r < 3; ++r) alike.add(std::vector<double>{4.0, 3.0});
  ASSERT_TRUE(alike.done());
  EXPECT_EQ(alike.selected(), 0U);
}

struct Study {
  double pcs = 0.0, mean_observations = 0.0, mean_fixed = 0.0;
};

// KN on k = 4 normal systems in the slippage configuration (the least favourable one for the guarantee):
// three at 0, the best at +-delta. Each run's common component (sd 2, shared by all systems like CRN)
// cancels in the differences; independent noise of sd 1 per system leaves differences of variance 2.
Study kn_study(bool smallest) {
  constexpr std::size_t kSystems = 4, kN0 = 10, kReplications = 1000;
  constexpr double kDelta = 0.5;
  const std::array<double, kSystems> means{0.0, 0.0, 0.0, smallest ? -kDelta : kDelta};
  std::size_t correct = 0;
  double observations = 0.0, fixed = 0.0;
  for (std::size_t rep = 0; rep < kReplications; ++rep) {
    auto rng = ergopark::random::make_rng(20010601, rep);
    KimNelson kn(kSystems, kN0, 0.95, kDelta, smallest);
    std::vector<double> values(kSystems);
    while (!kn.done() && kn.observations() < 100000) {
      const double common = 2.0 * ergopark::random::standard_normal(rng);
      for (std::size_t i = 0; i < kSystems; ++i) values[i] = means[i] + common + ergopark::random::standard_normal(rng);
      kn.add(values);
    }
    if (kn.done() && kn.selected() == kSystems - 1) ++correct;
    observations += static_cast<double>(kn.total_observations());
    fixed += static_cast<double>(stats::fixed_design_runs(kn));
  }
  const double m = static_cast<double>(kReplications);
  return {static_cast<double>(correct) / m, observations / m, fixed / m};
}

TEST(KimNelson, GuaranteeHoldsOnNormalData) {
  // KN promises PCS >= 0.95 here. 1000 macro-replications estimate it with a binomial standard error of
  // sqrt(0.95 * 0.05 / 1000) = 0.0069 at the bound: allow three of them (0.021), so a correct procedure
  // fails with probability ~0.1 % (and the seeds are fixed). KN is conservative; well above the bound is
  // expected.
  constexpr double kTolerance = 3.0 * 0.0069;
  for (const bool smallest : {false, true}) {
    const Study study = kn_study(smallest);
    std::cout << "[ KN       ] " << (smallest ? "smallest" : "largest") << ": PCS " << study.pcs
              << ", mean observations " << study.mean_observations << " vs fixed design " << study.mean_fixed
              << '\n';
    EXPECT_GE(study.pcs, 0.95 - kTolerance);
    // Elimination saves runs against running every system to the truncation point.
    EXPECT_LT(study.mean_observations, study.mean_fixed);
  }
}

TEST(Tost, EquivalentWhenTheIntervalLiesInside) {
  // The duality: p <= alpha exactly when the (1 - 2 alpha) interval lies inside (-tol, tol).
  const std::vector<double> d{0.05, 0.10, 0.15, 0.10, 0.05, 0.15};
  const Interval i95 = stats::mean_interval(d, 0.95), i90 = stats::mean_interval(d, 0.90);
  const double edge = std::max(std::abs(i90.low), std::abs(i90.high));
  EXPECT_LE(stats::tost_p_value(i95, 1.0), 0.05);
  EXPECT_NEAR(stats::tost_p_value(i95, edge), 0.05, 1e-9);  // the interval's end on the tolerance
  EXPECT_LT(stats::tost_p_value(i95, edge * 1.01), 0.05);
  EXPECT_GT(stats::tost_p_value(i95, edge * 0.99), 0.05);
  // Straddling: mean 0.9, se 0.5 against tolerance 1.
  Interval straddle;
  straddle.n = 10;
  straddle.mean = 0.9;
  straddle.se = 0.5;
  straddle.df = 9;
  straddle.low = 0.9 - 0.5 * stats::t_quantile(0.95, 9);
  straddle.high = 0.9 + 0.5 * stats::t_quantile(0.95, 9);
  straddle.has_interval = true;
  EXPECT_GT(straddle.high, 1.0);
  EXPECT_GT(stats::tost_p_value(straddle, 1.0), 0.05);
}

TEST(Tost, MatchesClosedForms) {
  // df 2: P(T > t) = 1/2 - t / (2 sqrt(t^2 + 2)). d = 0, se = 1, tol 2: both tails at t = 2.
  Interval i;
  i.n = 3;
  i.se = 1.0;
  i.df = 2.0;
  i.has_interval = true;
  EXPECT_NEAR(stats::tost_p_value(i, 2.0), 0.5 - 1.0 / std::sqrt(6.0), 1e-12);
  i.mean = 0.5;  // the nearer tolerance, 1.5 away, gives the larger p
  EXPECT_NEAR(stats::tost_p_value(i, 2.0), 0.5 - 1.5 / (2.0 * std::sqrt(4.25)), 1e-12);
  i.mean = -0.5;
  EXPECT_NEAR(stats::tost_p_value(i, 2.0), 0.5 - 1.5 / (2.0 * std::sqrt(4.25)), 1e-12);
  // Beyond the tolerance: |-3| - 1 = 2 standard errors on the estimate's side, plus |-3| + 1 = 4 on the
  // other (H0's worst case, a true difference of +-tolerance), df 1 (Cauchy: P(T > t) = 1/2 - atan(t)/pi).
  Interval far;
  far.n = 2;
  far.mean = -3.0;
  far.se = 1.0;
  far.df = 1.0;
  far.has_interval = true;
  EXPECT_NEAR(stats::beyond_tolerance_p_value(far, 1.0),
              1.0 - (std::atan(2.0) + std::atan(4.0)) / std::numbers::pi, 1e-12);
  EXPECT_GT(stats::beyond_tolerance_p_value(far, 4.0), 0.5);
  // A tolerance of 0: the two-sided test of a zero difference.
  EXPECT_NEAR(stats::beyond_tolerance_p_value(far, 0.0), 1.0 - 2.0 * std::atan(3.0) / std::numbers::pi, 1e-12);
}

TEST(Tost, WithoutSpreadTheEstimateDecides) {
  const Interval point = stats::mean_interval(std::vector<double>{0.3, 0.3, 0.3}, 0.95);
  EXPECT_EQ(stats::tost_p_value(point, 0.5), 0.0);
  EXPECT_EQ(stats::tost_p_value(point, 0.2), 1.0);
  EXPECT_EQ(stats::beyond_tolerance_p_value(point, 0.2), 0.0);
  EXPECT_EQ(stats::beyond_tolerance_p_value(point, 0.5), 1.0);
  const Interval one = stats::mean_interval(std::vector<double>{-0.3}, 0.95);
  EXPECT_EQ(stats::tost_p_value(one, 0.5), 0.0);
  EXPECT_EQ(stats::beyond_tolerance_p_value(one, 0.5), 1.0);
}

TEST(Holm, MatchesWorkedExample) {
  // Four p-values at alpha 0.05 (Holm's method, e.g. its Wikipedia example): sorted 0.005 <= 0.05 / 4,
  // 0.01 <= 0.05 / 3, then 0.03 > 0.05 / 2 stops: H4 and H1 rejected.
  EXPECT_EQ(stats::holm_reject(std::vector<double>{0.01, 0.04, 0.03, 0.005}, 0.05),
            (std::vector<bool>{true, false, false, true}));
  // Step-down stops at the first failure (0.03 > 0.05 / 2) even though 0.045 alone would pass its 0.05.
  EXPECT_EQ(stats::holm_reject(std::vector<double>{0.03, 0.001, 0.045}, 0.05), (std::vector<bool>{false, true, false}));
  // All pass their thresholds: 0.001 <= 0.05 / 3, 0.02 <= 0.05 / 2, 0.045 <= 0.05.
  EXPECT_EQ(stats::holm_reject(std::vector<double>{0.02, 0.001, 0.045}, 0.05), (std::vector<bool>{true, true, true}));
  // Equal p-values: 0.01 <= 0.02 / 2, then 0.01 <= 0.02.
  EXPECT_EQ(stats::holm_reject(std::vector<double>{0.01, 0.01}, 0.02), (std::vector<bool>{true, true}));
  EXPECT_EQ(stats::holm_reject(std::vector<double>{0.011, 0.011}, 0.02), (std::vector<bool>{false, false}));
  EXPECT_TRUE(stats::holm_reject(std::vector<double>{}, 0.05).empty());
  EXPECT_THROW(stats::holm_reject(std::vector<double>{0.01, std::nan("")}, 0.05), std::invalid_argument);
}

}  // namespace
