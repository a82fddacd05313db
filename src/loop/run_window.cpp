#include "loop/run_window.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ergopark::loop {
namespace {

bool city_has_reference(const FeedbackLoop& loop) { return !std::isnan(loop.city_reference_at(0)); }

}  // namespace

RunWindow::RunWindow(const FeedbackLoop& loop, const SignalLayout& layout, std::size_t from, std::size_t steps)
    : loop_(loop), signals_(layout.size()), suburbs_(layout.num_suburbs()), from_(from), steps_(steps),
      occupancy_(2 * layout.num_suburbs()), city_(city_has_reference(loop)),
      sums_(layout.size() + layout.num_suburbs() + (city_ ? 1 : 0), 0.0), means_(sums_.size()) {
  if (from >= steps) throw std::invalid_argument("run window: its first step must come before the last step");
}

std::vector<std::string> RunWindow::columns(const FeedbackLoop& loop, const SignalLayout& layout) {
  std::vector<std::string> names = layout.names();
  for (const auto& sub : layout.suburbs()) names.push_back("square_error." + sub);
  if (city_has_reference(loop)) names.push_back("square_error." + layout.locations().back());
  return names;
}

void RunWindow::add(std::size_t k, std::span<const double> row) {
  if (k < from_) return;
  for (std::size_t s = 0; s < signals_; ++s) sums_[s] += row[s];
  const std::vector<double>& r = loop_.references_at(k);
  for (std::size_t j = 0; j < suburbs_; ++j) {
    const double e = row[occupancy_ + j] - r[j];
    sums_[signals_ + j] += e * e;
  }
  if (city_) {
    const double e = row[occupancy_ + suburbs_] - loop_.city_reference_at(k);
    sums_[signals_ + suburbs_] += e * e;
  }
}

std::span<const double> RunWindow::finish() {
  const double n = static_cast<double>(steps_ - from_);
  std::transform(sums_.begin(), sums_.end(), means_.begin(), [n](double sum) { return sum / n; });
  std::fill(sums_.begin(), sums_.end(), 0.0);
  return means_;
}

}  // namespace ergopark::loop
