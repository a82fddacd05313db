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
  first_run_ = 0;
  run_columns_ = 0;
  run_means_.clear();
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

void StepStatistics::add_run(std::size_t run, std::span<const double> means) {
  if (means.empty()) throw std::invalid_argument("step statistics: a run's row of means is empty");
  if (runs() == 0) {
    first_run_ = run;
    run_columns_ = means.size();
  } else if (run != first_run_ + runs() || means.size() != run_columns_) {
    throw std::invalid_argument("step statistics: runs' rows out of order or of different lengths");
  }
  run_means_.insert(run_means_.end(), means.begin(), means.end());
}

void StepStatistics::merge(const StepStatistics& other) {
  if (other.steps_ != steps_ || other.signals_ != signals_)
    throw std::invalid_argument("step statistics: merging tables of different shapes");
  // The runs' rows first: a table whose rows do not follow on is refused before anything is changed.
  if (other.runs() > 0 && runs() > 0 &&
      (other.first_run_ != first_run_ + runs() || other.run_columns_ != run_columns_))
    throw std::invalid_argument("step statistics: merging runs that do not follow on");
  if (other.runs() > 0 && runs() == 0) {
    first_run_ = other.first_run_;
    run_columns_ = other.run_columns_;
  }
  run_means_.insert(run_means_.end(), other.run_means_.begin(), other.run_means_.end());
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
  return Raw{std::vector<double>(count_.begin(), count_.end()), mean_, m2_, min_, max_, run_means_};
}

void StepStatistics::write_flat(std::span<double> out) const {
  if (out.size() != flat_size()) throw std::invalid_argument("step statistics: flat array of the wrong size");
  std::transform(count_.begin(), count_.end(), out.begin(), [](std::size_t n) { return static_cast<double>(n); });
  double* at = out.data() + steps_;
  for (const auto* part : {&mean_, &m2_, &min_, &max_}) at = std::copy(part->begin(), part->end(), at);
  *at++ = static_cast<double>(first_run_);
  *at++ = static_cast<double>(runs());
  *at++ = static_cast<double>(run_columns_);
  std::copy(run_means_.begin(), run_means_.end(), at);
}

void StepStatistics::read_flat(std::span<const double> in) {
  const std::size_t fixed = flat_size(steps_, signals_, 0, 0);
  const auto whole = [](double x) { return x >= 0.0 && x < 9.0e15 && x == std::floor(x); };
  if (in.size() < fixed || !whole(in[fixed - 3]) || !whole(in[fixed - 2]) || !whole(in[fixed - 1]))
    throw std::invalid_argument("step statistics: flat array of the wrong size");
  const auto runs = static_cast<std::size_t>(in[fixed - 2]);
  const auto columns = static_cast<std::size_t>(in[fixed - 1]);
  if ((runs > 0 && columns == 0) || (columns > 0 && runs > (in.size() - fixed) / columns) ||
      in.size() != flat_size(steps_, signals_, columns, runs))
    throw std::invalid_argument("step statistics: flat array of the wrong size");
  std::transform(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(steps_), count_.begin(),
                 [](double n) { return static_cast<std::size_t>(n); });
  const double* at = in.data() + steps_;
  for (auto* part : {&mean_, &m2_, &min_, &max_}) {
    std::copy(at, at + part->size(), part->begin());
    at += part->size();
  }
  first_run_ = static_cast<std::size_t>(in[fixed - 3]);
  run_columns_ = runs == 0 ? 0 : columns;
  run_means_.assign(in.begin() + static_cast<std::ptrdiff_t>(fixed), in.end());
}

std::vector<double> serialise(const StepStatistics& stats) {
  std::vector<double> data(stats.flat_size());
  stats.write_flat(data);
  return data;
}

StepStatistics deserialise(std::size_t steps, std::size_t signals, std::span<const double> data) {
  StepStatistics stats(steps, signals);
  stats.read_flat(data);
  return stats;
}

}  // namespace ergopark::loop
