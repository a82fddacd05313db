#pragma once
// Multinomial logit: p_l = exp(U_l) / sum_m exp(U_m), computed through log-sum-exp so that any finite
// utilities (the paper's lag loops can wind incentives up to 1e4, utilities to 1e6) give finite
// probabilities that sum to one.
#include <span>

namespace ergopark::choice {

// log(sum_l exp(u_l)); finite for any finite u. Requires u non-empty.
double log_sum_exp(std::span<const double> utilities);

// p_l = exp(u_l - log_sum_exp(u)). Requires p.size() == u.size() > 0.
void logit_probabilities(std::span<const double> utilities, std::span<double> probabilities);

}  // namespace ergopark::choice
