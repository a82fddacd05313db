#include "choice/population.hpp"

#include "choice/logit.hpp"

#include <boost/random/binomial_distribution.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ergopark::choice {
namespace {

constexpr double kTwoTo32 = 4294967296.0;

}  // namespace

Population::Population(std::span<const DriverClass> classes, random::Rng& taste_rng, std::size_t multinomial_from)
    : multinomial_from_(multinomial_from) {
  if (classes.empty()) throw std::invalid_argument("population: no driver classes");
  num_suburbs_ = classes.front().incentive_weight.size();
  std::size_t groups = 0;
  for (const DriverClass& c : classes) {
    if (c.incentive_weight.size() != num_suburbs_ || c.attribute_utility.size() != num_suburbs_ + 1)
      throw std::invalid_argument("population: class '" + c.name + "' has " +
                                  std::to_string(c.incentive_weight.size()) + " incentive weights and " +
                                  std::to_string(c.attribute_utility.size()) +
                                  " location utilities; expected M and M + 1 with M = " +
                                  std::to_string(num_suburbs_));
    groups += c.taste.heterogeneous() ? c.count : (c.count > 0 ? 1 : 0);
    num_drivers_ += c.count;
    class_names_.push_back(c.name);
  }
  if (num_drivers_ == 0) throw std::invalid_argument("population: no drivers");

  const auto locations = static_cast<Eigen::Index>(num_locations());
  const auto suburbs = static_cast<Eigen::Index>(num_suburbs_);
  base_.resize(static_cast<Eigen::Index>(groups), locations);
  money_weight_.resize(static_cast<Eigen::Index>(groups), locations);
  Eigen::Index g = 0;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const DriverClass& dc = classes[c];
    const bool each_own = dc.taste.heterogeneous();
    const std::size_t n_groups = each_own ? dc.count : (dc.count > 0 ? 1 : 0);
    double mean_weight = 0.0;
    for (double w : dc.incentive_weight) mean_weight += w / static_cast<double>(num_suburbs_);
    const double fee_weight = dc.city_fee_weight.value_or(-mean_weight);
    for (std::size_t i = 0; i < n_groups; ++i, ++g) {
      const double z = each_own ? random::standard_normal(taste_rng) : 0.0;
      const double w = each_own ? random::standard_normal(taste_rng) : 0.0;
      for (Eigen::Index j = 0; j < suburbs; ++j)
        money_weight_(g, j) = dc.incentive_weight[static_cast<std::size_t>(j)] + dc.taste.incentive_weight_sd * z;
      money_weight_(g, suburbs) = fee_weight - dc.taste.incentive_weight_sd * z;
      for (Eigen::Index l = 0; l < locations; ++l) base_(g, l) = dc.attribute_utility[static_cast<std::size_t>(l)];
      base_(g, suburbs) += dc.city_bias + dc.taste.bias_sd * w;
      group_size_.push_back(each_own ? 1 : dc.count);
      group_class_.push_back(c);
      group_end_driver_.push_back((group_end_driver_.empty() ? 0 : group_end_driver_.back()) + group_size_.back());
    }
    heterogeneous_class_.push_back(each_own);
    if (!each_own && n_groups > 0)
      (drawn_at_once(static_cast<std::size_t>(g) - 1) ? multinomial_groups_ : shared_groups_).push_back(static_cast<std::size_t>(g) - 1);
    if (each_own && n_groups > 0)
      singleton_classes_.push_back(SingletonClass{c, static_cast<std::size_t>(g) - n_groups, n_groups});
  }
  for (const auto* list : {&shared_groups_, &multinomial_groups_})
    for (const std::size_t h : *list) {
      const auto row = static_cast<Eigen::Index>(h);
      for (Eigen::Index l = 0; l < locations; ++l) homogeneous_rows_.push_back(base_(row, l));
      for (Eigen::Index l = 0; l < locations; ++l) homogeneous_rows_.push_back(money_weight_(row, l));
    }
}

bool Population::drawn_at_once(std::size_t g) const {
  return !heterogeneous_class_[group_class_[g]] && group_size_[g] >= multinomial_from_;
}

std::size_t Population::group_of_driver(std::size_t driver) const {
  if (driver >= num_drivers_)
    throw std::out_of_range("population: driver " + std::to_string(driver) + " of " + std::to_string(num_drivers_));
  return static_cast<std::size_t>(
      std::upper_bound(group_end_driver_.begin(), group_end_driver_.end(), driver) - group_end_driver_.begin());
}

std::size_t Population::class_of_driver(std::size_t driver) const { return group_class_[group_of_driver(driver)]; }

void Population::driver_utilities(std::size_t driver, std::span<const double> offer, std::span<double> out) const {
  group_utilities(group_of_driver(driver), offer, out);
}

void Population::group_utilities(std::size_t group, std::span<const double> offer, std::span<double> out) const {
  assert(group < group_size_.size() && (offer.size() == num_suburbs_ || offer.size() == num_locations()) &&
         out.size() == num_locations());
  const auto g = static_cast<Eigen::Index>(group);
  for (std::size_t l = 0; l < num_locations(); ++l) out[l] = base_(g, static_cast<Eigen::Index>(l));
  for (std::size_t l = 0; l < offer.size(); ++l) out[l] += money_weight_(g, static_cast<Eigen::Index>(l)) * offer[l];
}

double Population::group_money_weight(std::size_t group, std::size_t location) const {
  assert(group < group_size_.size() && location < num_locations());
  return money_weight_(static_cast<Eigen::Index>(group), static_cast<Eigen::Index>(location));
}

Population::Workspace Population::make_workspace() const {
  Workspace ws;
  ws.weight.resize(base_.rows(), base_.cols());
  ws.thresholds.resize(num_suburbs_);
  ws.utility.resize(num_locations());
  // Random bits for every driver of the shared groups at once (and for any one group in sample_given).
  std::size_t words = 0, largest = 1;  // a driver of a heterogeneous class is a group of one
  for (const std::size_t g : shared_groups_) {
    words += (group_size_[g] + 1) / 2;
    largest = std::max(largest, (group_size_[g] + 1) / 2);
  }
  ws.probabilities.resize(num_locations());
  ws.bits.resize(std::max(words, largest));
  return ws;
}

void Population::count_group(std::size_t g, std::span<const std::uint64_t> bits, Workspace& ws,
                             std::span<double> counts) const {
  // A driver's location is the number of cumulative thresholds at or below its 32-bit uniform; each
  // 64-bit draw serves two drivers (the last one alone takes the high half). Counting, per threshold,
  // the uniforms at or above it is comparisons the compiler vectorises.
  const std::size_t n = group_size_[g];
  const std::size_t pairs = n / 2;
  assert(bits.size() == (n + 1) / 2);
  double* c = counts.data() + group_class_[g] * num_locations();
  std::uint64_t previous = n;
  for (std::size_t j = 0; j < num_suburbs_; ++j) {
    const std::uint64_t t = ws.thresholds[j];
    std::uint64_t at_or_above = 0;
    for (std::size_t i = 0; i < pairs; ++i)
      at_or_above += static_cast<std::uint64_t>((bits[i] & 0xffffffffULL) >= t) + static_cast<std::uint64_t>((bits[i] >> 32) >= t);
    if (n % 2 == 1) at_or_above += static_cast<std::uint64_t>((bits[pairs] >> 32) >= t);
    c[j] += static_cast<double>(previous - at_or_above);
    previous = at_or_above;
  }
  c[num_suburbs_] += static_cast<double>(previous);
}

void Population::sample(std::span<const double> offer, random::Rng& rng, Workspace& ws,
                        std::span<double> counts) const {
  assert((offer.size() == num_suburbs_ || offer.size() == num_locations()) &&
         counts.size() == num_classes() * num_locations());
  if (!singleton_classes_.empty()) {
    const auto locations = static_cast<Eigen::Index>(num_locations());
    // Log-sum-exp form: subtract each driver's largest utility before exponentiating. Column-wise
    // operations over all drivers at once, which Eigen vectorises (exp included).
    ws.weight = base_;
    for (std::size_t l = 0; l < offer.size(); ++l)
      if (offer[l] != 0.0) ws.weight.col(static_cast<Eigen::Index>(l)) += money_weight_.col(static_cast<Eigen::Index>(l)) * offer[l];
    ws.top = ws.weight.col(0);
    for (Eigen::Index l = 1; l < locations; ++l) ws.top = ws.top.max(ws.weight.col(l));
    ws.total.setZero(ws.weight.rows());
    for (Eigen::Index l = 0; l < locations; ++l) {
      ws.weight.col(l) = (ws.weight.col(l) - ws.top).exp();
      ws.total += ws.weight.col(l);
    }
    sample_singletons(rng, ws, counts);
  }
  // Groups of identical drivers (homogeneous classes) are few: plain loops, and one draw of random bits
  // for all the drivers of the groups drawn driver by driver.
  if (!shared_groups_.empty()) rng.fill(ws.bits);
  const double* row = homogeneous_rows_.data();
  std::size_t offset = 0;
  for (const std::size_t g : shared_groups_) {
    const double* u = ws.utility.data();
    // Thresholds scale the cumulative weights to 2^32 with one division.
    const double scale = kTwoTo32 / group_weights(row, offer, ws.utility);
    row += 2 * num_locations();
    double cumulative = 0.0;
    for (std::size_t j = 0; j < num_suburbs_; ++j) {
      cumulative += u[j];
      ws.thresholds[j] = static_cast<std::uint64_t>(std::min(cumulative * scale, kTwoTo32));
    }
    const std::size_t words = (group_size_[g] + 1) / 2;
    count_group(g, std::span<const std::uint64_t>(ws.bits).subspan(offset, words), ws, counts);
    offset += words;
  }
  for (const std::size_t g : multinomial_groups_) {
    const double total = group_weights(row, offer, ws.utility);
    row += 2 * num_locations();
    for (std::size_t l = 0; l < num_locations(); ++l) ws.probabilities[l] = ws.utility[l] / total;
    draw_multinomial(group_size_[g], ws.probabilities, rng, counts.subspan(group_class_[g] * num_locations(), num_locations()));
  }
}

double Population::group_weights(const double* row, std::span<const double> offer, std::span<double> weights) const {
  // U_l = base_l + gamma_l0 offer_l (as group_utilities), then log-sum-exp: weights exp(U_l - max U), the
  // largest exactly 1.
  const std::size_t locations = num_locations();
  const double* money = row + locations;
  double top = -std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < locations; ++l) {
    double u = row[l];
    if (l < offer.size()) u += money[l] * offer[l];
    weights[l] = u;
    top = std::max(top, u);
  }
  double total = 0.0;
  for (double& w : weights) total += w = w == top ? 1.0 : std::exp(w - top);
  return total;
}

void Population::sample_singletons(random::Rng& rng, Workspace& ws, std::span<double> counts) const {
  // The same rule as draw_group (location = number of thresholds floor(cumulative * 2^32 / total) at or
  // below the driver's 32-bit uniform), evaluated for all drivers at once, column by column.
  const Eigen::Index groups = ws.weight.rows();
  ws.driver_bits.resize(static_cast<std::size_t>((groups + 1) / 2));
  rng.fill(ws.driver_bits);
  ws.uniform.resize(groups);
  for (Eigen::Index i = 0; i < groups; ++i) {
    const std::uint64_t bits = ws.driver_bits[static_cast<std::size_t>(i / 2)];
    ws.uniform(i) = static_cast<double>(i % 2 == 0 ? bits & 0xffffffffULL : bits >> 32);
  }
  ws.scale = kTwoTo32 / ws.total;
  ws.cumulative.setZero(groups);
  ws.location.setZero(groups);
  for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(num_suburbs_); ++j) {
    ws.cumulative += ws.weight.col(j);
    ws.location += (ws.uniform >= (ws.cumulative * ws.scale).floor()).cast<double>();
  }
  const std::size_t locations = num_locations();
  for (const SingletonClass& c : singleton_classes_) {
    const auto segment = ws.location.segment(static_cast<Eigen::Index>(c.first_group), static_cast<Eigen::Index>(c.groups));
    for (std::size_t l = 0; l < locations; ++l)
      counts[c.index * locations + l] += static_cast<double>((segment == static_cast<double>(l)).count());
  }
}

void Population::sample_given(std::span<const double> class_probabilities, random::Rng& rng, Workspace& ws,
                              std::span<double> counts) const {
  const std::size_t locations = num_locations();
  assert(class_probabilities.size() == num_classes() * locations && counts.size() == class_probabilities.size());
  for (std::size_t g = 0; g < group_size_.size(); ++g) {
    const double* p = class_probabilities.data() + group_class_[g] * locations;
    if (drawn_at_once(g)) {
      draw_multinomial(group_size_[g], std::span<const double>(p, locations), rng, counts.subspan(group_class_[g] * locations, locations));
      continue;
    }
    double cumulative = 0.0;
    for (std::size_t j = 0; j < num_suburbs_; ++j) {
      cumulative += p[j];
      ws.thresholds[j] = static_cast<std::uint64_t>(std::min(cumulative, 1.0) * kTwoTo32);
    }
    const std::span<std::uint64_t> bits(ws.bits.data(), (group_size_[g] + 1) / 2);
    rng.fill(bits);
    count_group(g, bits, ws, counts);
  }
}

std::size_t Population::sample_driver(std::size_t driver, std::span<const double> offer, random::Rng& rng,
                                      std::span<const double> learned) const {
  std::vector<double> utility(num_locations());
  driver_utilities(driver, offer, utility);
  assert(learned.empty() || learned.size() == utility.size());
  for (std::size_t l = 0; l < learned.size(); ++l) utility[l] += learned[l];
  logit_probabilities(utility, utility);
  return draw_location(utility, rng);
}

const ClassesFrom* change_at(std::span<const ClassesFrom> changes, std::size_t k) {
  const auto it = std::find_if(changes.begin(), changes.end(), [k](const ClassesFrom& c) { return c.step == k; });
  return it == changes.end() ? nullptr : &*it;
}

std::vector<double> random_choice_probabilities(std::size_t classes, std::size_t locations, random::Rng& rng) {
  std::vector<double> p(classes * locations);
  for (std::size_t c = 0; c < classes; ++c) {
    double* row = p.data() + c * locations;
    double sum = 0.0;
    for (std::size_t l = 0; l < locations; ++l) sum += row[l] = random::standard_exponential(rng);
    for (std::size_t l = 0; l < locations; ++l) row[l] /= sum;
  }
  return p;
}

void draw_multinomial(std::size_t n, std::span<const double> probabilities, random::Rng& rng, std::span<double> counts) {
  assert(counts.size() == probabilities.size() && !probabilities.empty());
  // Location l takes Binomial(left, p_l / (mass of l and those after it)) of the drivers left.
  auto left = static_cast<long long>(n);
  double mass = 1.0;
  for (std::size_t l = 0; l + 1 < probabilities.size() && left > 0; ++l) {
    // Rounding can leave `mass` a hair below probabilities[l] (or zero) on the last locations.
    const double p = probabilities[l] <= 0.0 ? 0.0 : probabilities[l] >= mass ? 1.0 : probabilities[l] / mass;
    const long long x = p == 0.0 ? 0 : p == 1.0 ? left : boost::random::binomial_distribution<long long, double>(left, p)(rng);
    counts[l] += static_cast<double>(x);
    left -= x;
    mass -= probabilities[l];
  }
  counts.back() += static_cast<double>(left);
}

std::size_t draw_location(std::span<const double> probabilities, random::Rng& rng) {
  assert(!probabilities.empty());
  const double u = random::uniform01(rng);
  double cumulative = 0.0;
  for (std::size_t l = 0; l + 1 < probabilities.size(); ++l) {
    cumulative += probabilities[l];
    if (u < cumulative) return l;
  }
  return probabilities.size() - 1;
}

}  // namespace ergopark::choice
