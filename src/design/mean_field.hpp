#pragma once
// The loop with every driver replaced by its expectation, y[k] = E[y](pi[k]) (the limit of many
// drivers): deterministic, and where the linearisation is unstable it shows what the loop does
// instead of diverging, a limit cycle of all-or-nothing swings, whose amplitude is what the per-step
// spread across runs measures once runs lose their common phase.
#include "choice/population.hpp"
#include "loop/feedback_loop.hpp"

#include <vector>

namespace ergopark::design {

// Half the peak-to-peak range of each suburb's expected occupancy over the second half of `steps`
// steps of the mean-field loop, started as a run starts (filters empty, controllers at rest).
std::vector<double> mean_field_swing(const loop::FeedbackLoop& loop, const choice::Population& population,
                                     std::size_t steps = 400);

}  // namespace ergopark::design
