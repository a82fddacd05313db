#pragma once
// What `compare` writes: the policies of a scenario side by side on common random numbers, ranked for a
// planner. Per policy, over steps from_step..K-1: the RMS error of each suburb's occupancy to its
// reference (events included), the day-to-day swing, the City's occupancy and congestion, the incentive
// paid and what it paid per car kept out of the CBD, against no incentives.
#include "loop/signals.hpp"
#include "loop/step_statistics.hpp"
#include "scenario/scenario.hpp"

#include <string>
#include <vector>

namespace ergopark::app {

struct PolicyOutcome {
  std::string name;
  loop::SignalLayout layout;
  loop::StepStatistics stats;
};

// comparison.csv: policy,metric,mean,std for every signal, then the ranking's derived figures.
std::string comparison_csv(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes, std::size_t from_step);
// comparison.md: the ranking, then every signal with its change against `none` (the first outcome).
std::string comparison_markdown(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                                std::size_t from_step);

}  // namespace ergopark::app
