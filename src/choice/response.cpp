#include "choice/response.hpp"

#include "choice/logit.hpp"

#include <vector>

namespace ergopark::choice {

Response response(const Population& population, std::span<const double> offer) {
  const auto locations = static_cast<Eigen::Index>(population.num_locations());
  Response r{Eigen::VectorXd::Zero(locations), Eigen::MatrixXd::Zero(locations, locations),
             Eigen::MatrixXd::Zero(locations, locations),
             Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(population.num_classes()), locations)};
  std::vector<double> p(population.num_locations());
  for (std::size_t g = 0; g < population.num_groups(); ++g) {
    population.group_utilities(g, offer, p);
    logit_probabilities(p, p);
    const Eigen::Map<const Eigen::VectorXd> pg(p.data(), locations);
    const auto n = static_cast<double>(population.group_size(g));
    r.expected += n * pg;
    r.class_expected.row(static_cast<Eigen::Index>(population.group_class(g))) += n * pg.transpose();
    Eigen::MatrixXd cov = -n * pg * pg.transpose();
    cov.diagonal() += n * pg;
    r.covariance += cov;
    for (Eigen::Index m = 0; m < locations; ++m)
      r.jacobian.col(m) += population.group_money_weight(g, static_cast<std::size_t>(m)) * cov.col(m);
  }
  return r;
}

Eigen::VectorXd expected_occupancy(const Population& population, std::span<const double> offer) {
  const auto locations = static_cast<Eigen::Index>(population.num_locations());
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(locations);
  std::vector<double> p(population.num_locations());
  for (std::size_t g = 0; g < population.num_groups(); ++g) {
    population.group_utilities(g, offer, p);
    logit_probabilities(p, p);
    expected += static_cast<double>(population.group_size(g)) * Eigen::Map<const Eigen::VectorXd>(p.data(), locations);
  }
  return expected;
}

}  // namespace ergopark::choice
