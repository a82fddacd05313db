#pragma once
// The estimators behind `ergopark diagnose` (Theorem 1's ergodicity, measured): distances between
// empirical distributions, the autocorrelation time and batch-means standard error of a time series,
// quantiles and histograms. Pure functions of their inputs; none of them logs or draws.
#include <cstddef>
#include <span>
#include <vector>

namespace ergopark::analysis {

// Wasserstein-1 distance between the empirical distributions of a and b, two samples of the same size:
// the mean of |a_(i) - b_(i)| over their order statistics. Both must be sorted ascending and non-empty.
double wasserstein1_sorted(std::span<const double> a, std::span<const double> b);

// The autocorrelation of a stationary series, from its autocorrelation function rho(t) (computed by FFT):
//   integrated: tau_int = 1 + 2 sum_t rho(t), by Geyer's initial monotone sequence (sums of pairs
//               rho(2m) + rho(2m + 1) while they are positive and decreasing), so var(mean) ~ tau_int
//               var(x) / n. Below 1 for a series that swings back and forth (herding);
//   memory:     the last lag at which |rho(t)| is at least 1/e, searched up to lag n / 4 (for
//               rho(t) = a^t that is the exponential autocorrelation time -1 / ln a, rounded down): how
//               long the series remembers, swings included. `memory_found` is false when |rho| is still
//               at least 1/e at lag n / 4 (the series is too short for its memory; a lower bound then).
// A constant series has tau_int = 1 and memory 0.
struct Autocorrelation {
  double integrated = 1.0;
  std::size_t memory = 0;
  bool memory_found = true;
};
Autocorrelation autocorrelation(std::span<const double> x);

// The autocorrelation function rho(0..n-1) of x (rho(0) = 1; all zero for a constant series).
std::vector<double> autocorrelation_function(std::span<const double> x);

// Mean of a correlated series with its batch-means standard error: the series' last b * batches values
// in consecutive batches of b = max(ceil(sqrt(n)), 10 memory) (at most n / 20, so at least 20 batches;
// memory as above), SE = std of the batch means / sqrt(batches). `mean` is over the whole series.
struct BatchMeans {
  double mean = 0.0;
  double standard_error = 0.0;
  std::size_t batch_size = 0;
  std::size_t batches = 0;
};
BatchMeans batch_means(std::span<const double> x, std::size_t memory);

// Centred moving average over `window` steps (x[k - window/2 .. k + (window-1)/2]), the window cut at
// both ends of the series.
std::vector<double> moving_average(std::span<const double> x, std::size_t window);

// Mean and sample standard deviation (n - 1) of x; std 0 for fewer than two values.
struct MeanStd {
  double mean = 0.0;
  double std = 0.0;
};
MeanStd mean_std(std::span<const double> x);

// The q-quantile of sorted values (non-empty), interpolating linearly between order statistics
// (numpy's default, "type 7").
double quantile_sorted(std::span<const double> sorted, double q);

// Counts of sorted values in consecutive bins [edges[i], edges[i + 1]). Integer-valued data (drivers)
// gets bins centred on integers, one integer wide or wider so that there are at most 80; other data 60
// equal bins over [min, max] (the maximum counted in the last bin).
struct Histogram {
  std::vector<double> edges;
  std::vector<std::size_t> counts;
};
Histogram histogram_sorted(std::span<const double> sorted);

}  // namespace ergopark::analysis
