#include "policy/policy.hpp"

#include <algorithm>

namespace ergopark::policy {

void Policy::initial_state(std::span<double> x) const { std::fill(x.begin(), x.end(), 0.0); }

}  // namespace ergopark::policy
