#pragma once
// The operating point pi*: the incentives at which the logit's expected occupancies equal the
// references, E[y_j](pi*) = r_j for every suburb j, solved for all suburbs together (a suburb's
// incentive also draws drivers from the others). It is the model's best constant incentive: the
// feedforward of a tuned controller, and the point where the closed loop is linearised.
#include "choice/population.hpp"
#include "choice/response.hpp"
#include "control/controller.hpp"

#include <optional>
#include <span>
#include <vector>

namespace ergopark::design {

struct OperatingPoint {
  std::vector<double> incentive;          // pi*, per suburb (at a limit where the reference is unreachable)
  choice::Response response;              // the logit's response at pi*
  std::vector<std::size_t> unreachable;   // suburbs whose reference no incentive within its limits reaches
  // The suburbs' block of the response: J (M x M) and the covariance of their occupancies (M x M).
  Eigen::MatrixXd jacobian() const;
  Eigen::MatrixXd covariance() const;
  // sqrt(Cov[y_j, y_j]): the binomial floor of suburb j's spread.
  std::vector<double> binomial_floor() const;
};

// Solves E[y_j](pi) = r_j within each suburb's limits (none: any finite incentive). A reference is
// unreachable when it is at or beyond what the logit can give inside the limits (0 or every driver
// with none; the occupancy at the limit with them); its incentive then stays at the nearest limit.
OperatingPoint operating_point(const choice::Population& population, std::span<const double> reference,
                               std::span<const std::optional<control::Limits>> limits);

// The City's operating point along an actuator: the scale u in [limits.min, limits.max] of `direction`
// (an offer, M + 1: incentives then the City's fee change) at which E[y_City](u direction) = r_City, and
// the slope dE[y_City]/du there. E[y_City] falls as u grows along any direction of incentives and fee
// >= 0 (gross substitutes), so bisection finds it; `reached` is false when the reference lies outside
// what the limits give (u is then the nearer limit).
struct CityOperatingPoint {
  double scale = 0.0;
  double slope = 0.0;
  bool reached = false;
};
CityOperatingPoint city_operating_point(const choice::Population& population, std::span<const double> direction,
                                        double reference, control::Limits limits);

}  // namespace ergopark::design
