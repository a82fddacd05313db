#pragma once
// The drivers: the "plant" of the paper's Fig. 2 in its abstract form. Each driver i chooses a location
// l in {Suburb_1, ..., Suburb_M, City} with multinomial-logit probabilities over
//   U_j    = gamma_j0 * pi_j + sum_k gamma_jk X_jk           (suburb j = 0..M-1)
//   U_City = bias + gamma_C0 * f + sum_k gamma_Ck X_Ck        (location index M)
// pi_j is suburb j's incentive and f the change of the City's parking fee (0 unless a CBD price policy
// sets it): together the offer, M + 1 numbers, City last. gamma_C0 < 0 is the utility of a unit of fee.
// Locations are indexed 0..M-1 for the suburbs and M for the City everywhere in ergopark.
#include "choice/learning.hpp"
#include "random/random.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ergopark::choice {

// Taste heterogeneity within a class (mixed logit). Driver i of the class gets
//   gamma^i_j0 = gamma_j0 + incentive_weight_sd * z_i   (one z_i ~ N(0,1) for all suburbs: the driver's
//   gamma^i_C0 = gamma_C0 - incentive_weight_sd * z_i    sensitivity to money, received or paid)
//   bias^i     = bias + bias_sd * w_i                    (w_i ~ N(0,1))
struct Taste {
  double incentive_weight_sd = 0.0;
  double bias_sd = 0.0;
  bool heterogeneous() const { return incentive_weight_sd > 0.0 || bias_sd > 0.0; }
};

// A class of drivers (the paper's populations, e.g. electric and combustion cars).
struct DriverClass {
  std::string name;
  std::size_t count = 0;
  std::vector<double> incentive_weight;   // gamma_j0 per suburb, size M
  std::vector<double> attribute_utility;  // sum_k gamma_lk X_lk per location, size M + 1 (City last)
  double city_bias = 0.0;
  Taste taste;
  // gamma_C0, utility per unit of the City's fee; unset: minus the mean incentive weight (a unit of money
  // charged weighs what a unit paid does).
  std::optional<double> city_fee_weight;
  // Attributes learned from the plant day to day (learning.hpp); attribute_utility holds their initial values.
  std::vector<MeasuredAttribute> measured;
};

// The classes in force from a step on (events: a fare rise, demand growth, ...). A run starts with its
// initial classes; each change replaces them all from its step until the next change.
struct ClassesFrom {
  std::size_t step = 0;
  std::vector<DriverClass> classes;
};

// The change that starts at step k, if any (changes sorted by step).
const ClassesFrom* change_at(std::span<const ClassesFrom> changes, std::size_t k);

// Random initial conditions (the paper's Section IV): for each class, choice probabilities drawn
// uniformly on the simplex (Dirichlet(1, ..., 1)); classes x locations, row-major.
std::vector<double> random_choice_probabilities(std::size_t classes, std::size_t locations, random::Rng& rng);

// One draw from `probabilities` (summing to one): the index l with probability probabilities[l].
std::size_t draw_location(std::span<const double> probabilities, random::Rng& rng);

// Groups of at least this many identical drivers draw their counts from the multinomial distribution
// at once (conditional binomials, exact in distribution) instead of one uniform per driver: a
// multinomial costs about the same whatever the group's size, per-driver draws grow with it, and from
// here on it is no slower (ergopark_bench's GroupDraws: even at 128 drivers since the generator makes
// words 256 at a time, 1.3x at 256, 160x at 65536; docs/benchmarks.md). The paper's classes (20 and 80)
// stay below it, so their random stream is unchanged.
inline constexpr std::size_t kMultinomialFrom = 128;

// Adds to counts[l] (size of probabilities) a draw of the numbers of n drivers choosing each location l
// with probability probabilities[l] (summing to one): Multinomial(n, p) as a binomial per location of
// those left, each exact (Boost.Random's binomial_distribution).
void draw_multinomial(std::size_t n, std::span<const double> probabilities, random::Rng& rng, std::span<double> counts);

// The drivers of one run. Drivers with identical utilities form a group (a homogeneous class is one
// group; a heterogeneous class is one group per driver), so the same code samples both at full speed.
// Drivers are numbered class by class, in the order of the classes given.
// Immutable once built; sampling state lives in a Workspace owned by the caller.
class Population {
 public:
  // Throws std::invalid_argument on inconsistent sizes or an empty population. Heterogeneous tastes
  // are drawn from taste_rng. Groups of multinomial_from or more drivers draw their counts at once.
  Population(std::span<const DriverClass> classes, random::Rng& taste_rng, std::size_t multinomial_from = kMultinomialFrom);

  std::size_t num_suburbs() const { return num_suburbs_; }
  std::size_t num_locations() const { return num_suburbs_ + 1; }
  std::size_t num_classes() const { return class_names_.size(); }
  std::size_t num_drivers() const { return num_drivers_; }
  std::size_t num_groups() const { return group_size_.size(); }
  const std::vector<std::string>& class_names() const { return class_names_; }
  std::size_t class_of_driver(std::size_t driver) const;

  // Every `offer` below is the incentives pi_j (M), optionally followed by the City's fee change f (M + 1;
  // f = 0 when absent).
  // Utilities U_l of one driver at the given offer, into out (size M + 1).
  void driver_utilities(std::size_t driver, std::span<const double> offer, std::span<double> out) const;

  // Groups of identical drivers, for computing with the logit's expectations rather than draws:
  // group g has group_size(g) drivers of class group_class(g), utilities U_l and money weights gamma_gl0
  // (l < M: the incentive weight of suburb l; l = M: the City's fee weight).
  std::size_t group_size(std::size_t g) const { return group_size_[g]; }
  std::size_t group_class(std::size_t g) const { return group_class_[g]; }
  void group_utilities(std::size_t g, std::span<const double> offer, std::span<double> out) const;
  double group_money_weight(std::size_t g, std::size_t location) const;

  // Scratch space for sample(); reused across steps so the hot loop never allocates.
  struct Workspace {
    Eigen::ArrayXXd weight;  // groups x locations
    Eigen::ArrayXd top, total, uniform, scale, cumulative, location;  // per group
    std::vector<std::uint64_t> driver_bits;
    std::vector<double> utility;           // one group's utilities, then probabilities
    std::vector<std::uint64_t> thresholds;  // cumulative probabilities scaled to 2^32, per suburb
    std::vector<std::uint64_t> bits;        // random bits of the shared groups' drivers, two per entry
    std::vector<double> probabilities;      // a multinomial group's, per location
  };
  Workspace make_workspace() const;

  // Every driver draws a location from the logit at `offer`; adds the number of drivers of class c
  // choosing location l to counts[c * (M + 1) + l].
  void sample(std::span<const double> offer, random::Rng& rng, Workspace& ws,
              std::span<double> counts) const;

  // Every driver of class c draws from class_probabilities[c * (M + 1) + l] instead (the paper's random
  // initial conditions); counts as above.
  void sample_given(std::span<const double> class_probabilities, random::Rng& rng, Workspace& ws,
                    std::span<double> counts) const;

  // One driver's draw at `offer` (a SUMO commuter choosing at departure), its utilities raised by
  // `learned` per location when given (Learning::utility_shift). Returns the location.
  std::size_t sample_driver(std::size_t driver, std::span<const double> offer, random::Rng& rng,
                            std::span<const double> learned = {}) const;

 private:
  std::size_t group_of_driver(std::size_t driver) const;
  // Whether group g (of a homogeneous class, of multinomial_from or more drivers) draws its counts at once.
  bool drawn_at_once(std::size_t g) const;
  // Draws group g's drivers from ws.thresholds (cumulative probabilities scaled to 2^32), one 32-bit
  // uniform each from `bits`, and adds them to their class's row of counts.
  void count_group(std::size_t g, std::span<const std::uint64_t> bits, Workspace& ws, std::span<double> counts) const;
  // A homogeneous group's logit weights exp(U_l - max U) at `offer` into weights (size M + 1), from its
  // row of homogeneous_rows_; returns their sum.
  double group_weights(const double* row, std::span<const double> offer, std::span<double> weights) const;
  // Draws every driver of the heterogeneous classes (groups of one) in one vectorised pass.
  void sample_singletons(random::Rng& rng, Workspace& ws, std::span<double> counts) const;

  struct SingletonClass {
    std::size_t index, first_group, groups;
  };
  std::vector<SingletonClass> singleton_classes_;  // heterogeneous classes: one group per driver
  std::vector<bool> heterogeneous_class_;
  std::vector<std::size_t> shared_groups_;  // groups of the homogeneous classes, drawn driver by driver
  std::vector<std::size_t> multinomial_groups_;  // groups of the homogeneous classes, drawn at once
  std::size_t multinomial_from_;
  // Each homogeneous group's base_ row then money_weight_ row (2 (M + 1) values), in the order of
  // shared_groups_ then multinomial_groups_: the per-group loops read them contiguously.
  std::vector<double> homogeneous_rows_;

  std::size_t num_suburbs_ = 0;
  std::size_t num_drivers_ = 0;
  std::vector<std::string> class_names_;
  Eigen::ArrayXXd base_;             // groups x locations: attribute utilities, City bias included
  Eigen::ArrayXXd money_weight_;      // groups x locations: gamma_j0 per suburb, gamma_C0 for the City
  std::vector<std::size_t> group_size_;
  std::vector<std::size_t> group_class_;
  std::vector<std::size_t> group_end_driver_;  // prefix sums of group sizes
};

}  // namespace ergopark::choice
