#include "choice/logit.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ergopark::choice {

double log_sum_exp(std::span<const double> utilities) {
  assert(!utilities.empty());
  const double top = *std::max_element(utilities.begin(), utilities.end());
  double sum = 0.0;
  for (double u : utilities) sum += std::exp(u - top);
  return top + std::log(sum);
}

void logit_probabilities(std::span<const double> utilities, std::span<double> probabilities) {
  assert(utilities.size() == probabilities.size() && !utilities.empty());
  const double top = *std::max_element(utilities.begin(), utilities.end());
  double sum = 0.0;
  for (std::size_t l = 0; l < utilities.size(); ++l) {
    probabilities[l] = std::exp(utilities[l] - top);
    sum += probabilities[l];
  }
  for (double& p : probabilities) p /= sum;
}

}  // namespace ergopark::choice
