#include "choice/learning.hpp"

#include "choice/population.hpp"

#include <algorithm>
#include <cassert>

namespace ergopark::choice {

double smoothed(double previous, double measured, double smoothing) {
  return (1.0 - smoothing) * previous + smoothing * measured;
}

Learning::Learning(std::span<const DriverClass> classes) { adopt(classes); }

void Learning::adopt(std::span<const DriverClass> classes) {
  std::vector<std::vector<Learned>> next(classes.size());
  for (std::size_t c = 0; c < classes.size(); ++c)
    for (const MeasuredAttribute& a : classes[c].measured) {
      Learned learned{a, a.initial};
      if (c < classes_.size()) {
        const auto& before = classes_[c];
        const auto same = std::find_if(before.begin(), before.end(),
                                       [&a](const Learned& l) { return l.attribute.measure == a.measure; });
        if (same != before.end()) learned.value = same->value;
      }
      next[c].push_back(std::move(learned));
    }
  classes_ = std::move(next);
  shift_.assign(classes.size(), std::vector<double>(classes.empty() ? 0 : classes.front().attribute_utility.size(), 0.0));
  update_shifts();
}

void Learning::end_day(Measure measure, std::span<const double> sums, std::span<const double> counts) {
  for (auto& learned : classes_)
    for (Learned& l : learned) {
      if (l.attribute.measure != measure) continue;
      assert(sums.size() == l.value.size() && counts.size() == l.value.size());
      for (std::size_t i = 0; i < l.value.size(); ++i)
        if (counts[i] > 0.0) l.value[i] = smoothed(l.value[i], sums[i] / counts[i], l.attribute.smoothing);
    }
  update_shifts();
}

void Learning::update_shifts() {
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    std::fill(shift_[c].begin(), shift_[c].end(), 0.0);
    for (const Learned& l : classes_[c])
      for (std::size_t i = 0; i < shift_[c].size(); ++i)
        shift_[c][i] += l.attribute.weight[i] * (l.value[i] - l.attribute.initial[i]);
  }
}

}  // namespace ergopark::choice
