#include "analysis/diagnose_statistics.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <complex>
#include <limits>

namespace ergopark::analysis {
namespace {

constexpr double kOneOverE = 0.36787944117144233;

}  // namespace

double wasserstein1_sorted(std::span<const double> a, std::span<const double> b) {
  assert(a.size() == b.size() && !a.empty());
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - b[i]);
  return sum / static_cast<double>(a.size());
}

MeanStd mean_std(std::span<const double> x) {
  MeanStd r;
  if (x.empty()) return r;
  for (double v : x) r.mean += v;
  r.mean /= static_cast<double>(x.size());
  if (x.size() < 2) return r;
  double m2 = 0.0;
  for (double v : x) m2 += (v - r.mean) * (v - r.mean);
  r.std = std::sqrt(m2 / static_cast<double>(x.size() - 1));
  return r;
}

std::vector<double> autocorrelation_function(std::span<const double> x) {
  const std::size_t n = x.size();
  const double mean = mean_std(x).mean;
  // Zero-padded to a power of two >= 2n, so the circular correlation of the FFT is the linear one.
  std::size_t padded = 1;
  while (padded < 2 * n) padded *= 2;
  std::vector<double> centred(padded, 0.0);
  for (std::size_t i = 0; i < n; ++i) centred[i] = x[i] - mean;
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, centred);
  for (auto& f : spectrum) f = std::norm(f);
  std::vector<double> covariance;
  fft.inv(covariance, spectrum);
  std::vector<double> rho(n, 0.0);
  if (!(covariance[0] > 0.0)) return rho;
  for (std::size_t t = 0; t < n; ++t) rho[t] = covariance[t] / covariance[0];
  return rho;
}

Autocorrelation autocorrelation(std::span<const double> x) {
  const std::vector<double> rho = autocorrelation_function(x);
  Autocorrelation r;
  if (rho.empty() || rho[0] == 0.0) return r;
  const std::size_t max_lag = x.size() / 4;
  double sum = 0.0, previous = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; 2 * m + 1 <= max_lag; ++m) {
    const double pair = std::min(rho[2 * m] + rho[2 * m + 1], previous);
    if (!(pair > 0.0)) break;
    sum += pair;
    previous = pair;
  }
  // A series that alternates exactly would give -1: the variance of its mean vanishes, no less.
  r.integrated = std::max(0.0, 2.0 * sum - 1.0);
  std::size_t t = max_lag;
  while (t > 0 && std::abs(rho[t]) < kOneOverE) --t;
  r.memory = t;
  r.memory_found = t < max_lag;
  return r;
}

BatchMeans batch_means(std::span<const double> x, std::size_t memory) {
  assert(x.size() >= 20);
  const std::size_t n = x.size();
  BatchMeans r;
  r.mean = mean_std(x).mean;
  const auto by_length = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const std::size_t by_correlation = 10 * memory;
  r.batch_size = std::min(std::max(by_length, by_correlation), n / 20);
  r.batches = n / r.batch_size;
  // The last batches * batch_size values: what is left over is dropped from the start, the end of the
  // burn-in, furthest from stationarity.
  const std::size_t first = n - r.batches * r.batch_size;
  std::vector<double> means(r.batches);
  for (std::size_t b = 0; b < r.batches; ++b)
    means[b] = mean_std(x.subspan(first + b * r.batch_size, r.batch_size)).mean;
  r.standard_error = mean_std(means).std / std::sqrt(static_cast<double>(r.batches));
  return r;
}

std::vector<double> moving_average(std::span<const double> x, std::size_t window) {
  assert(window > 0);
  std::vector<double> out(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const std::size_t first = k >= window / 2 ? k - window / 2 : 0;
    const std::size_t end = std::min(x.size(), k + (window - 1) / 2 + 1);
    out[k] = mean_std(x.subspan(first, end - first)).mean;
  }
  return out;
}

double quantile_sorted(std::span<const double> sorted, double q) {
  assert(!sorted.empty() && q >= 0.0 && q <= 1.0);
  const double position = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Histogram histogram_sorted(std::span<const double> sorted) {
  assert(!sorted.empty());
  const double lo = sorted.front(), hi = sorted.back();
  const bool integers = std::all_of(sorted.begin(), sorted.end(), [](double v) { return v == std::round(v); });
  Histogram h;
  if (integers) {
    const auto span = static_cast<std::size_t>(hi - lo) + 1;
    const std::size_t width = (span + 79) / 80;
    const std::size_t bins = (span + width - 1) / width;
    for (std::size_t i = 0; i <= bins; ++i) h.edges.push_back(lo - 0.5 + static_cast<double>(i * width));
  } else if (hi == lo) {
    h.edges = {lo - 0.5, lo + 0.5};
  } else {
    constexpr std::size_t kBins = 60;
    for (std::size_t i = 0; i <= kBins; ++i)
      h.edges.push_back(lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(kBins));
  }
  const std::size_t bins = h.edges.size() - 1;
  h.counts.assign(bins, 0);
  std::size_t bin = 0;
  for (double v : sorted) {
    while (bin + 1 < bins && v >= h.edges[bin + 1]) ++bin;
    ++h.counts[bin];
  }
  return h;
}

}  // namespace ergopark::analysis
