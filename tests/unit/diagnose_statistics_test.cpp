// The estimators behind `ergopark diagnose` (analysis/diagnose_statistics.hpp): exact cases, and an AR(1)
// series whose autocorrelation is known, x[k] = a x[k-1] + z[k], z ~ N(0, 1), a = 0.8:
//   rho(t) = a^t, tau_int = (1 + a) / (1 - a) = 9, exponential time -1 / ln a = 4.48 (memory 4),
//   SE of the mean = sqrt(tau_int var(x) / n) with var(x) = 1 / (1 - a^2).
// Tolerances are 5 standard errors of each estimator at n = 200000 (fixed seed), stated at each check.
#include "analysis/diagnose_statistics.hpp"
#include "random/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace {

using namespace ergopark::analysis;

constexpr double kA = 0.8;
constexpr std::size_t kN = 200000;

std::vector<double> ar1(std::uint64_t seed) {
  ergopark::random::Rng rng = ergopark::random::make_rng(seed, 0);
  std::vector<double> x(kN);
  double previous = ergopark::random::standard_normal(rng) / std::sqrt(1.0 - kA * kA);  // stationary start
  for (double& v : x) previous = v = kA * previous + ergopark::random::standard_normal(rng);
  return x;
}

TEST(DiagnoseStatistics, WassersteinOfShiftedSamplesIsTheShift) {
  const std::vector<double> a{0, 1, 2, 3}, b{0.5, 1.5, 2.5, 3.5};
  EXPECT_DOUBLE_EQ(wasserstein1_sorted(a, b), 0.5);
  EXPECT_DOUBLE_EQ(wasserstein1_sorted(a, a), 0.0);
  // Order statistics, not pairs as given: {0, 0, 10, 10} against {0, 10, 10, 10} moves one unit of mass 10.
  EXPECT_DOUBLE_EQ(wasserstein1_sorted(std::vector<double>{0, 0, 10, 10}, std::vector<double>{0, 10, 10, 10}), 2.5);
}

TEST(DiagnoseStatistics, AutocorrelationOfAnAr1Series) {
  const std::vector<double> x = ar1(3);
  const std::vector<double> rho = autocorrelation_function(x);
  EXPECT_DOUBLE_EQ(rho[0], 1.0);
  // SE of rho(t) at n = 2e5 for this series is about sqrt((1 + a^2) / (1 - a^2) / n) = 0.005.
  for (std::size_t t = 1; t <= 5; ++t) EXPECT_NEAR(rho[t], std::pow(kA, static_cast<double>(t)), 0.025) << t;
  const Autocorrelation r = autocorrelation(x);
  // Geyer's estimator at this n has an SE of about 0.25 (a few times sqrt(2 W / n) tau).
  EXPECT_NEAR(r.integrated, (1 + kA) / (1 - kA), 1.25);
  // rho(4) = 0.41 and rho(5) = 0.33 lie 8 SEs either side of 1/e.
  EXPECT_EQ(r.memory, 4U);
  EXPECT_TRUE(r.memory_found);
}

TEST(DiagnoseStatistics, SwingingSeriesHasAShortIntegratedTimeButAMemory) {
  // Herding's signature: y swings back and forth, so its mean settles faster than independent draws'
  // (tau_int < 1) while it remembers its phase (memory > 0).
  ergopark::random::Rng rng = ergopark::random::make_rng(5, 0);
  std::vector<double> x(20000);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = (k % 2 == 0 ? 1.0 : -1.0) + 0.3 * ergopark::random::standard_normal(rng);
  const Autocorrelation r = autocorrelation(x);
  EXPECT_LT(r.integrated, 0.5);
  EXPECT_EQ(r.memory, x.size() / 4);  // |rho(t)| ~ 0.9 at every lag: longer than the series can tell
  EXPECT_FALSE(r.memory_found);
}

TEST(DiagnoseStatistics, ConstantSeries) {
  const std::vector<double> x(100, 7.0);
  const Autocorrelation r = autocorrelation(x);
  EXPECT_EQ(r.integrated, 1.0);
  EXPECT_EQ(r.memory, 0U);
  const BatchMeans b = batch_means(x, r.memory);
  EXPECT_EQ(b.mean, 7.0);
  EXPECT_EQ(b.standard_error, 0.0);
}

TEST(DiagnoseStatistics, BatchMeansStandardErrorOfAnAr1Series) {
  const std::vector<double> x = ar1(11);
  const BatchMeans b = batch_means(x, 4);
  EXPECT_EQ(b.batch_size, 448U);  // ceil(sqrt(2e5)) beats 10 x memory
  EXPECT_EQ(b.batches, kN / 448);
  const double se = std::sqrt((1 + kA) / (1 - kA) / (1 - kA * kA) / static_cast<double>(kN));
  // The SE estimate from 446 batch means has a relative SE of 1 / sqrt(2 x 446) = 3.3%; 5 of those.
  EXPECT_NEAR(b.standard_error / se, 1.0, 0.17);
  EXPECT_NEAR(b.mean, 0.0, 5 * se);
  // A long memory asks for long batches, but never fewer than 20 of them.
  EXPECT_EQ(batch_means(x, 100000).batches, 20U);
}

TEST(DiagnoseStatistics, MeanStdAndQuantilesAsNumpy) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(mean_std(x).mean, 3.0);
  EXPECT_DOUBLE_EQ(mean_std(x).std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.1), 1.4);  // numpy.quantile([1, 2, 3, 4, 5], 0.1)
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile_sorted(x, 1.0), 5.0);
}

TEST(DiagnoseStatistics, MovingAverageIsCentredAndCutAtTheEnds) {
  const std::vector<double> x{1, 2, 3, 4, 5};
  EXPECT_EQ(moving_average(x, 3), (std::vector<double>{1.5, 2, 3, 4, 4.5}));
  EXPECT_EQ(moving_average(x, 1), x);
}

TEST(DiagnoseStatistics, HistogramOfDriversHasIntegerBins) {
  const std::vector<double> x{0, 0, 1, 3};
  const Histogram h = histogram_sorted(x);
  EXPECT_EQ(h.edges, (std::vector<double>{-0.5, 0.5, 1.5, 2.5, 3.5}));
  EXPECT_EQ(h.counts, (std::vector<std::size_t>{2, 1, 0, 1}));
  // 0..200 drivers: 201 values in bins 3 wide (at most 80 bins), every value counted once.
  std::vector<double> wide(201);
  std::iota(wide.begin(), wide.end(), 0.0);
  const Histogram w = histogram_sorted(wide);
  EXPECT_EQ(w.counts.size(), 67U);
  EXPECT_EQ(w.edges[1] - w.edges[0], 3.0);
  EXPECT_EQ(std::accumulate(w.counts.begin(), w.counts.end(), std::size_t{0}), wide.size());
}

TEST(DiagnoseStatistics, HistogramOfIncentivesHasEqualBinsOverTheRange) {
  const std::vector<double> x{-1.5, 0.25, 0.5, 2.5};
  const Histogram h = histogram_sorted(x);
  ASSERT_EQ(h.counts.size(), 60U);
  EXPECT_EQ(h.edges.front(), -1.5);
  EXPECT_EQ(h.edges.back(), 2.5);
  EXPECT_EQ(h.counts.front(), 1U);
  EXPECT_EQ(h.counts.back(), 1U);  // the maximum, in the last bin
  EXPECT_EQ(std::accumulate(h.counts.begin(), h.counts.end(), std::size_t{0}), x.size());
  EXPECT_EQ(histogram_sorted(std::vector<double>{0.3, 0.3}).counts, (std::vector<std::size_t>{2}));
}

}  // namespace
