#include "loop/step_statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ergopark::loop {

StepStatistics::StepStatistics(std::size_t steps, std::size_t signals)
    : steps_(steps), signals_(signals), count_(steps, 0), mean_(steps * signals, 0.0), m2_(steps * signals, 0.0),
      min_(steps * signals, std::numeric_limits<double>::infinity()),
      max_(steps * signals, -std::numeric_limits<double>::infinity()) {}

void StepStatistics::clear() {
  std::fill(count_.begin(), count_.end(), 0);
  std::fill(mean_.begin(), mean_.end(), 0.0);
  std::fill(m2_.begin(), m2_.end(), 0.0);
  std::fill(min_.begin(), min_.end(), std::numeric_limits<double>::infinity());
  std::fill(max_.begin(), max_.end(), -std::numeric_limits<double>::infinity());
}

bool StepStatistics::ensure_shape(std::size_t steps, std::size_t signals) {
  if (steps == steps_ && signals == signals_) return false;
  *this = StepStatistics(steps, signals);
  return true;
}

void StepStatistics::add(std::size_t step, std::span<const double> row) {
  assert(step < steps_ && row.size() == signals_);
  const double inv_n = 1.0 / static_cast<double>(++count_[step]);
  double* mean = mean_.data() + at(step, 0);
  double* m2 = m2_.data() + at(step, 0);
  double* lo = min_.data() + at(step, 0);
  double* hi = max_.data() + at(step, 0);
  for (std::size_t s = 0; s < signals_; ++s) {
    const double x = row[s];
    const double delta = x - mean[s];
    mean[s] += delta * inv_n;
    m2[s] += delta * (x - mean[s]);
    lo[s] = std::min(lo[s], x);
    hi[s] = std::max(hi[s], x);
  }
}

void StepStatistics::merge(const StepStatistics& other) {
  if (other.steps_ != steps_ || other.signals_ != signals_)
    throw std::invalid_argument("step statistics: merging tables of different shapes");
  for (std::size_t k = 0; k < steps_; ++k) {
    const std::size_t nb = other.count_[k];
    if (nb == 0) continue;
    const std::size_t na = count_[k];
    const double n = static_cast<double>(na + nb);
    const double wb = static_cast<double>(nb) / n;
    const double cross = static_cast<double>(na) * static_cast<double>(nb) / n;
    for (std::size_t s = 0; s < signals_; ++s) {
      const std::size_t i = at(k, s);
      const double delta = other.mean_[i] - mean_[i];
      mean_[i] += delta * wb;
      m2_[i] += other.m2_[i] + delta * delta * cross;
      min_[i] = std::min(min_[i], other.min_[i]);
      max_[i] = std::max(max_[i], other.max_[i]);
    }
    count_[k] = na + nb;
  }
}

double StepStatistics::stddev(std::size_t step, std::size_t signal) const {
  const std::size_t n = count_[step];
  if (n < 2) return 0.0;
  return std::sqrt(std::max(0.0, m2_[at(step, signal)]) / static_cast<double>(n - 1));
}

StepStatistics::Raw StepStatistics::raw() const {
  return Raw{std::vector<double>(count_.begin(), count_.end()), mean_, m2_, min_, max_};
}

void StepStatistics::write_flat(std::span<double> out) const {
  if (out.size() != flat_size(steps_, signals_)) throw std::invalid_argument("step statistics: flat array of the wrong size");
  std::transform(count_.begin(), count_.end(), out.begin(), [](std::size_t n) { return static_cast<double>(n); });
  double* at = out.data() + steps_;
  for (const auto* part : {&mean_, &m2_, &min_, &max_}) at = std::copy(part->begin(), part->end(), at);
}

void StepStatistics::read_flat(std::span<const double> in) {
  if (in.size() != flat_size(steps_, signals_)) throw std::invalid_argument("step statistics: flat array of the wrong size");
  std::transform(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(steps_), count_.begin(),
                 [](double n) { return static_cast<std::size_t>(n); });
  const double* at = in.data() + steps_;
  for (auto* part : {&mean_, &m2_, &min_, &max_}) {
    std::copy(at, at + part->size(), part->begin());
    at += part->size();
  }
}

std::vector<double> serialise(const StepStatistics& stats) {
  std::vector<double> data(StepStatistics::flat_size(stats.steps(), stats.signals()));
  stats.write_flat(data);
  return data;
}

StepStatistics deserialise(std::size_t steps, std::size_t signals, std::span<const double> data) {
  StepStatistics stats(steps, signals);
  stats.read_flat(data);
  return stats;
}

}  // namespace ergopark::loop
