#pragma once
// A run's means over the window [from, steps) that comparisons summarise: of every signal, and of the
// squared deviation (y - r)^2 of each location's occupancy from its reference in force (the suburbs,
// then the City where it has one), whose root is the run's RMS error. One row per run: the independent
// observations (one per run, common random numbers across policies) that intervals are taken from.
#include "loop/feedback_loop.hpp"
#include "loop/signals.hpp"

#include <span>
#include <string>
#include <vector>

namespace ergopark::loop {

class RunWindow {
 public:
  RunWindow(const FeedbackLoop& loop, const SignalLayout& layout, std::size_t from, std::size_t steps);

  // The row's columns: every signal's name, then square_error.<suburb> ... (and square_error.<City>).
  static std::vector<std::string> columns(const FeedbackLoop& loop, const SignalLayout& layout);
  std::size_t size() const { return sums_.size(); }

  // Step k's signals; steps before the window are passed over.
  void add(std::size_t k, std::span<const double> row);
  // The run's means; the window starts again empty for the next run.
  std::span<const double> finish();

 private:
  const FeedbackLoop& loop_;
  std::size_t signals_, suburbs_, from_, steps_;
  std::size_t occupancy_;  // the first occupancy column of a row
  bool city_;              // the City has a reference
  std::vector<double> sums_, means_;
};

}  // namespace ergopark::loop
