#include "design/operating_point.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ergopark::design {
namespace {

// Incentives beyond this move no one further for any sensible weight: utilities of 1e3 and more
// saturate the logit, so it bounds the search of a suburb without limits.
constexpr double kUnboundedIncentive = 1e3;
constexpr double kTolerance = 1e-9;  // vehicles

double expected_at(const choice::Population& population, std::vector<double>& pi, std::size_t j, double value) {
  pi[j] = value;
  return choice::expected_occupancy(population, pi)(static_cast<Eigen::Index>(j));
}

}  // namespace

Eigen::MatrixXd OperatingPoint::jacobian() const {
  const auto m = static_cast<Eigen::Index>(incentive.size());
  return response.jacobian.topLeftCorner(m, m);
}

Eigen::MatrixXd OperatingPoint::covariance() const {
  const auto m = static_cast<Eigen::Index>(incentive.size());
  return response.covariance.topLeftCorner(m, m);
}

std::vector<double> OperatingPoint::binomial_floor() const {
  std::vector<double> floor;
  for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(incentive.size()); ++j)
    floor.push_back(std::sqrt(std::max(0.0, response.covariance(j, j))));
  return floor;
}

OperatingPoint operating_point(const choice::Population& population, std::span<const double> reference,
                               std::span<const std::optional<control::Limits>> limits) {
  const std::size_t m = population.num_suburbs();
  assert(reference.size() == m && limits.size() == m);
  std::vector<double> lo(m), hi(m), pi(m, 0.0);
  for (std::size_t j = 0; j < m; ++j) {
    lo[j] = limits[j] ? limits[j]->min : -kUnboundedIncentive;
    hi[j] = limits[j] ? limits[j]->max : kUnboundedIncentive;
    pi[j] = std::clamp(0.0, lo[j], hi[j]);
  }
  // Nonlinear Gauss-Seidel: E[y_j] rises with pi_j and falls with the other suburbs' incentives (the
  // logit's gross substitutes), so solving each suburb's equation in turn by bisection converges
  // whatever the gains; each bisection is exact to kTolerance, and a sweep changes nothing at the end.
  std::vector<bool> at_limit(m, false);
  for (int sweep = 0; sweep < 500; ++sweep) {
    double change = 0.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double before = pi[j];
      double a = lo[j], b = hi[j];
      at_limit[j] = false;
      if (expected_at(population, pi, j, a) >= reference[j]) {
        pi[j] = a;
        at_limit[j] = true;
      } else if (expected_at(population, pi, j, b) <= reference[j]) {
        pi[j] = b;
        at_limit[j] = true;
      } else {
        for (int i = 0; i < 200 && b - a > 1e-13 * std::max(1.0, std::abs(a)); ++i) {
          const double mid = 0.5 * (a + b);
          const double y = expected_at(population, pi, j, mid);
          if (std::abs(y - reference[j]) < kTolerance) {
            a = b = mid;
            break;
          }
          (y < reference[j] ? a : b) = mid;
        }
        pi[j] = 0.5 * (a + b);
      }
      change = std::max(change, std::abs(pi[j] - before));
    }
    if (change < 1e-12) break;
  }
  OperatingPoint op{pi, choice::response(population, pi), {}};
  for (std::size_t j = 0; j < m; ++j)
    if (at_limit[j] && (!limits[j] || std::abs(op.response.expected(static_cast<Eigen::Index>(j)) - reference[j]) > 1e-6))
      op.unreachable.push_back(j);
  return op;
}

CityOperatingPoint city_operating_point(const choice::Population& population, std::span<const double> direction,
                                        double reference, control::Limits limits) {
  const auto city = static_cast<Eigen::Index>(population.num_suburbs());
  std::vector<double> offer(direction.size());
  const auto offer_at = [&](double u) {
    for (std::size_t l = 0; l < offer.size(); ++l) offer[l] = u * direction[l];
    return std::span<const double>(offer);
  };
  const auto city_at = [&](double u) { return choice::expected_occupancy(population, offer_at(u))(city); };
  double a = limits.min, b = limits.max;
  CityOperatingPoint p;
  if (const double at_min = city_at(a); at_min <= reference) {
    p.scale = a;
    p.reached = std::abs(at_min - reference) < 1e-6;
  } else if (const double at_max = city_at(b); at_max >= reference) {
    p.scale = b;
    p.reached = std::abs(at_max - reference) < 1e-6;
  } else {
    for (int i = 0; i < 200 && b - a > 1e-13 * std::max(1.0, std::abs(a)); ++i) {
      const double mid = 0.5 * (a + b);
      const double y = city_at(mid);
      if (std::abs(y - reference) < kTolerance) {
        a = b = mid;
        break;
      }
      (y > reference ? a : b) = mid;
    }
    p.scale = 0.5 * (a + b);
    p.reached = true;
  }
  const choice::Response r = choice::response(population, offer_at(p.scale));
  for (std::size_t l = 0; l < direction.size(); ++l) p.slope += r.jacobian(city, static_cast<Eigen::Index>(l)) * direction[l];
  return p;
}

}  // namespace ergopark::design
