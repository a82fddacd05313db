// Driver populations: validation, utilities, tastes and sampling (choice/population.hpp).
//
// The statistical tests below all use the same rule. A count of one class at one location, summed over
// n independent driver draws each landing there with probability p, is Binomial(n, p): mean n p, standard
// error sqrt(n p (1 - p)). We require |count - n p| <= 5 standard errors. With fixed seeds the tests are
// deterministic; 5 SE is chosen so that a correct sampler would pass for essentially any seed (a two-sided
// 5-sigma excursion has probability ~6e-7 per check), while the n used (10^5 .. 10^6 draws) makes the bound a
// small fraction of n p, so a sampler whose probabilities are off by a few percent (wrong thresholds, swapped
// locations, a driver dropped per batch) fails.
#include "choice/logit.hpp"
#include "choice/population.hpp"
#include "random/random.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using ergopark::choice::DriverClass;
using ergopark::choice::Population;
using ergopark::choice::Taste;
using ergopark::random::make_rng;
using ergopark::random::Rng;
using ergopark::test_support::paper_classes;

constexpr double kStandardErrors = 5.0;

Population make_population(const std::vector<DriverClass>& classes, std::uint64_t taste_seed = 99) {
  Rng taste_rng = make_rng(taste_seed, 0, 1);
  return Population(classes, taste_rng);
}

// Logit probabilities of a class's mean driver at `incentive`, computed from the class description (not
// through Population): U_j = gamma_j0 pi_j + sum_j, U_City = bias + sum_City.
std::vector<double> class_probabilities(const DriverClass& c, const std::vector<double>& incentive) {
  std::vector<double> u = c.attribute_utility;
  for (std::size_t j = 0; j < incentive.size(); ++j) u[j] += c.incentive_weight[j] * incentive[j];
  u.back() += c.city_bias;
  std::vector<double> p(u.size());
  ergopark::choice::logit_probabilities(u, p);
  return p;
}

// Checks `observed` counts of one class, over `draws` draws from `p`, within kStandardErrors (see the top).
void expect_binomial(const std::vector<double>& observed, const std::vector<double>& p, double draws,
                     const std::string& what) {
  ASSERT_EQ(observed.size(), p.size());
  for (std::size_t l = 0; l < p.size(); ++l) {
    const double mean = draws * p[l];
    const double se = std::sqrt(draws * p[l] * (1.0 - p[l]));
    EXPECT_LE(std::abs(observed[l] - mean), kStandardErrors * se + 1e-9)
        << what << ", location " << l << ": observed " << observed[l] << ", expected " << mean << " +- " << se;
  }
}

TEST(Population, SizesOfThePaperPopulation) {
  const Population population = make_population(paper_classes());
  EXPECT_EQ(population.num_suburbs(), 2U);
  EXPECT_EQ(population.num_locations(), 3U);
  EXPECT_EQ(population.num_classes(), 2U);
  EXPECT_EQ(population.num_drivers(), 100U);
  EXPECT_EQ(population.num_groups(), 2U);  // homogeneous classes: one group each
  EXPECT_EQ(population.class_names(), (std::vector<std::string>{"electric", "combustion"}));
}

TEST(Population, RejectsInconsistentSizes) {
  auto classes = paper_classes();
  classes[1].incentive_weight = {10.0};  // M = 1 while the first class has M = 2
  EXPECT_THROW(make_population(classes), std::invalid_argument);

  classes = paper_classes();
  classes[0].attribute_utility = {-62.28, -66.0};  // M entries instead of M + 1
  EXPECT_THROW(make_population(classes), std::invalid_argument);

  classes = paper_classes();
  classes[1].attribute_utility.push_back(0.0);  // M + 2
  EXPECT_THROW(make_population(classes), std::invalid_argument);
}

TEST(Population, RejectsEmptyPopulations) {
  EXPECT_THROW(make_population({}), std::invalid_argument);
  auto classes = paper_classes();
  classes[0].count = 0;
  classes[1].count = 0;
  EXPECT_THROW(make_population(classes), std::invalid_argument);
}

TEST(Population, EmptyClassIsAllowedAlongsideOthers) {
  auto classes = paper_classes();
  classes[0].count = 0;
  const Population population = make_population(classes);
  EXPECT_EQ(population.num_drivers(), 80U);
  EXPECT_EQ(population.num_classes(), 2U);
  EXPECT_EQ(population.class_of_driver(0), 1U);
  EXPECT_EQ(population.class_of_driver(79), 1U);
}

TEST(Population, ClassOfDriverNumbersClassByClass) {
  const Population population = make_population(paper_classes());
  for (std::size_t i = 0; i < 20; ++i) EXPECT_EQ(population.class_of_driver(i), 0U) << i;
  for (std::size_t i = 20; i < 100; ++i) EXPECT_EQ(population.class_of_driver(i), 1U) << i;
  EXPECT_THROW(static_cast<void>(population.class_of_driver(100)), std::out_of_range);
}

TEST(Population, DriverUtilitiesFollowTheModel) {
  const Population population = make_population(paper_classes());
  const std::vector<double> zero{0.0, 0.0};
  std::vector<double> u(3);
  population.driver_utilities(0, zero, u);
  EXPECT_DOUBLE_EQ(u[0], -62.28);
  EXPECT_DOUBLE_EQ(u[1], -66.0);
  EXPECT_NEAR(u[2], -18.12, 1e-12);  // bias 35 + City sum -53.12

  const std::vector<double> incentive{4.5, 5.5};
  population.driver_utilities(19, incentive, u);  // last electric driver
  EXPECT_NEAR(u[0], -62.28 + 45.0, 1e-12);
  EXPECT_NEAR(u[1], -66.0 + 55.0, 1e-12);
  EXPECT_NEAR(u[2], -18.12, 1e-12);
  population.driver_utilities(20, incentive, u);  // first combustion driver
  EXPECT_NEAR(u[0], -51.5 + 45.0, 1e-12);
  EXPECT_NEAR(u[1], -61.0 + 55.0, 1e-12);
  EXPECT_NEAR(u[2], 0.0, 1e-12);

  // Each suburb's utility depends on its own incentive only.
  const std::vector<double> only_second{0.0, 1.0};
  population.driver_utilities(50, only_second, u);
  EXPECT_DOUBLE_EQ(u[0], -51.5);
  EXPECT_DOUBLE_EQ(u[1], -61.0 + 10.0);
  EXPECT_DOUBLE_EQ(u[2], 0.0);
  EXPECT_THROW(population.driver_utilities(100, zero, u), std::out_of_range);
}

TEST(Population, PerSuburbIncentiveWeights) {
  std::vector<DriverClass> classes{DriverClass{"c", 3, {2.0, 7.0}, {1.0, 2.0, 3.0}, -1.0, {}, {}, {}}};
  const Population population = make_population(classes);
  std::vector<double> u(3);
  population.driver_utilities(2, std::vector<double>{10.0, 100.0}, u);
  EXPECT_DOUBLE_EQ(u[0], 1.0 + 20.0);
  EXPECT_DOUBLE_EQ(u[1], 2.0 + 700.0);
  EXPECT_DOUBLE_EQ(u[2], 3.0 - 1.0);
}

// Samples `steps` steps at `incentive`, checking each step's per-class totals, and returns the summed counts.
std::vector<double> sample_many(const Population& population, const std::vector<double>& incentive, std::size_t steps,
                                Rng& rng, const std::vector<std::size_t>& class_sizes) {
  const std::size_t locations = population.num_locations();
  Population::Workspace ws = population.make_workspace();
  std::vector<double> total(population.num_classes() * locations, 0.0), counts(total.size());
  for (std::size_t k = 0; k < steps; ++k) {
    std::fill(counts.begin(), counts.end(), 0.0);
    population.sample(incentive, rng, ws, counts);
    for (std::size_t c = 0; c < population.num_classes(); ++c) {
      const double sum = std::accumulate(counts.begin() + static_cast<std::ptrdiff_t>(c * locations),
                                         counts.begin() + static_cast<std::ptrdiff_t>((c + 1) * locations), 0.0);
      EXPECT_EQ(sum, static_cast<double>(class_sizes[c])) << "step " << k << ", class " << c;
      if (sum != static_cast<double>(class_sizes[c])) return total;
    }
    for (std::size_t i = 0; i < total.size(); ++i) total[i] += counts[i];
  }
  return total;
}

std::vector<double> row(const std::vector<double>& table, std::size_t c, std::size_t width) {
  return {table.begin() + static_cast<std::ptrdiff_t>(c * width),
          table.begin() + static_cast<std::ptrdiff_t>((c + 1) * width)};
}

TEST(PopulationSampling, PaperPopulationMatchesLogitFrequencies) {
  // 20000 steps of the paper's 100 drivers at pi = (4.5, 5.5): 4e5 electric and 1.6e6 combustion draws.
  const auto classes = paper_classes();
  const Population population = make_population(classes);
  for (const std::vector<double>& incentive : {std::vector<double>{4.5, 5.5}, std::vector<double>{5.15, 6.1}}) {
    SCOPED_TRACE(testing::Message() << "pi = (" << incentive[0] << ", " << incentive[1] << ")");
    Rng rng = make_rng(2024, 0);
    const std::size_t steps = 20000;
    const auto total = sample_many(population, incentive, steps, rng, {20, 80});
    for (std::size_t c = 0; c < 2; ++c)
      expect_binomial(row(total, c, 3), class_probabilities(classes[c], incentive),
                      static_cast<double>(steps * classes[c].count), classes[c].name);
  }
}

TEST(PopulationSampling, OddAndBatchBoundaryGroupSizes) {
  // Group sizes around the sampler's batch of 256 drivers and odd sizes (two drivers share a 64-bit draw).
  for (std::size_t count : {1U, 7U, 255U, 256U, 257U, 513U}) {
    SCOPED_TRACE(testing::Message() << count << " drivers");
    const std::vector<DriverClass> classes{DriverClass{"c", count, {1.0, 1.0}, {0.3, -0.4, 0.0}, 0.2, {}, {}, {}}};
    const Population population = make_population(classes);
    const std::vector<double> incentive{0.5, 1.0};
    Rng rng = make_rng(5, count);
    const std::size_t steps = 200000 / count + 1;
    const auto total = sample_many(population, incentive, steps, rng, {count});
    expect_binomial(total, class_probabilities(classes[0], incentive), static_cast<double>(steps * count), "class c");
  }
}

TEST(PopulationSampling, AddsToCountsInsteadOfOverwriting) {
  const Population population = make_population(paper_classes());
  Population::Workspace ws = population.make_workspace();
  Rng rng = make_rng(1, 2);
  std::vector<double> counts(6, 0.0);
  const std::vector<double> incentive{4.5, 5.5};
  population.sample(incentive, rng, ws, counts);
  population.sample(incentive, rng, ws, counts);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 40.0);
  EXPECT_EQ(counts[3] + counts[4] + counts[5], 160.0);
}

TEST(PopulationSampling, SameGeneratorStateGivesSameDraws) {
  const Population population = make_population(paper_classes());
  Population::Workspace ws = population.make_workspace();
  Rng a = make_rng(77, 3), b = make_rng(77, 3), c = make_rng(78, 3);
  const std::vector<double> incentive{5.15, 6.1};
  std::vector<double> ca(6), cb(6), cc(6);
  bool any_difference = false;
  for (int k = 0; k < 50; ++k) {
    std::fill(ca.begin(), ca.end(), 0.0), std::fill(cb.begin(), cb.end(), 0.0), std::fill(cc.begin(), cc.end(), 0.0);
    population.sample(incentive, a, ws, ca);
    population.sample(incentive, b, ws, cb);
    population.sample(incentive, c, ws, cc);
    EXPECT_EQ(ca, cb);
    any_difference = any_difference || ca != cc;
  }
  EXPECT_TRUE(any_difference) << "a different seed should give different draws";
}

TEST(PopulationSampling, SampleGivenMatchesTheGivenProbabilities) {
  const Population population = make_population(paper_classes());
  Population::Workspace ws = population.make_workspace();
  const std::vector<double> given{0.2, 0.3, 0.5,   // electric
                                  0.6, 0.1, 0.3};  // combustion
  Rng rng = make_rng(31, 0);
  const std::size_t steps = 20000;
  std::vector<double> total(6, 0.0), counts(6);
  for (std::size_t k = 0; k < steps; ++k) {
    std::fill(counts.begin(), counts.end(), 0.0);
    population.sample_given(given, rng, ws, counts);
    ASSERT_EQ(counts[0] + counts[1] + counts[2], 20.0);
    ASSERT_EQ(counts[3] + counts[4] + counts[5], 80.0);
    for (std::size_t i = 0; i < 6; ++i) total[i] += counts[i];
  }
  expect_binomial(row(total, 0, 3), {0.2, 0.3, 0.5}, 20.0 * steps, "electric");
  expect_binomial(row(total, 1, 3), {0.6, 0.1, 0.3}, 80.0 * steps, "combustion");
}

TEST(PopulationSampling, SampleGivenDegenerateProbabilitiesAreExact) {
  const Population population = make_population(paper_classes());
  Population::Workspace ws = population.make_workspace();
  Rng rng = make_rng(8, 8);
  const std::vector<std::vector<double>> cases = {
      {1.0, 0.0, 0.0, 0.0, 0.0, 1.0}, {0.0, 1.0, 0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 1.0, 0.0, 0.0}};
  for (const auto& given : cases)
    for (int k = 0; k < 20; ++k) {
      std::vector<double> counts(6, 0.0);
      population.sample_given(given, rng, ws, counts);
      for (std::size_t l = 0; l < 3; ++l) {
        EXPECT_EQ(counts[l], 20.0 * given[l]);
        EXPECT_EQ(counts[3 + l], 80.0 * given[3 + l]);
      }
    }
}

// A homogeneous class of kMultinomialFrom or more drivers draws its counts as one multinomial: its
// means follow the logit (the 5-SE rule above), and its step-to-step variances and the covariance of two
// suburbs' counts are the multinomial's, n p (1 - p) and -n p_1 p_2, not those of independent binomials.
// Over 4000 steps a sample variance has a relative standard error of sqrt(2 / 4000) = 2.2 % and a sample
// correlation one of (1 - r^2) / sqrt(4000) < 0.016; the bounds, 12 % and 0.08, are 5 of them.
TEST(PopulationSampling, LargeClassesDrawOneMultinomialWithTheLogitsMoments) {
  const std::size_t n = 2 * ergopark::choice::kMultinomialFrom + 1;
  const std::vector<DriverClass> classes{DriverClass{"c", n, {1.0, 1.0}, {0.3, -0.4, 0.0}, 0.2, {}, {}, {}}};
  const Population population = make_population(classes);
  Population::Workspace ws = population.make_workspace();
  const std::vector<double> incentive{0.5, 1.0};
  const std::vector<double> p = class_probabilities(classes[0], incentive);
  Rng rng = make_rng(17, 0);
  const std::size_t steps = 4000;
  std::vector<double> total(3, 0.0), sum_sq(3, 0.0), counts(3);
  double sum_01 = 0.0;
  for (std::size_t k = 0; k < steps; ++k) {
    std::fill(counts.begin(), counts.end(), 0.0);
    population.sample(incentive, rng, ws, counts);
    ASSERT_EQ(counts[0] + counts[1] + counts[2], static_cast<double>(n));
    for (std::size_t l = 0; l < 3; ++l) total[l] += counts[l], sum_sq[l] += counts[l] * counts[l];
    sum_01 += counts[0] * counts[1];
  }
  expect_binomial(total, p, static_cast<double>(steps * n), "class c");
  const double s = static_cast<double>(steps);
  std::vector<double> variance(3);
  for (std::size_t l = 0; l < 3; ++l) {
    variance[l] = (sum_sq[l] - total[l] * total[l] / s) / (s - 1);
    const double expected = static_cast<double>(n) * p[l] * (1 - p[l]);
    EXPECT_NEAR(variance[l], expected, 0.12 * expected) << "location " << l;
  }
  const double correlation = (sum_01 - total[0] * total[1] / s) / (s - 1) / std::sqrt(variance[0] * variance[1]);
  EXPECT_NEAR(correlation, -std::sqrt(p[0] * p[1] / ((1 - p[0]) * (1 - p[1]))), 0.08);
}

TEST(PopulationSampling, MultinomialDrawsAreExactWhereProbabilitiesAreZeroOrOne) {
  Rng rng = make_rng(3, 3);
  for (const std::vector<double>& p : {std::vector<double>{0.0, 1.0, 0.0}, std::vector<double>{0.0, 0.0, 1.0},
                                       std::vector<double>{1.0, 0.0, 0.0}, std::vector<double>{0.5, 0.0, 0.5}}) {
    std::vector<double> counts(3, 1.0);  // adds to what is there
    ergopark::choice::draw_multinomial(10000, p, rng, counts);
    EXPECT_EQ(counts[0] + counts[1] + counts[2], 10003.0);
    for (std::size_t l = 0; l < 3; ++l)
      if (p[l] == 0.0 || p[l] == 1.0) {
        EXPECT_EQ(counts[l], 1.0 + 10000.0 * p[l]) << "location " << l;
      }
  }
  const Population population = make_population(
      {DriverClass{"c", ergopark::choice::kMultinomialFrom, {1.0, 1.0}, {0.3, -0.4, 0.0}, 0.2, {}, {}, {}}});
  Population::Workspace ws = population.make_workspace();
  std::vector<double> counts(3, 0.0);
  population.sample_given(std::vector<double>{0.0, 1.0, 0.0}, rng, ws, counts);
  EXPECT_EQ(counts, (std::vector<double>{0.0, static_cast<double>(ergopark::choice::kMultinomialFrom), 0.0}));
}

TEST(PopulationSampling, SampleDriverMatchesTheDriversLogit) {
  const auto classes = paper_classes();
  const Population population = make_population(classes);
  // pi = (4.4, 4.8): the electric driver's utilities are (-18.28, -18, -18.12), all three locations likely.
  const std::vector<double> incentive{4.4, 4.8};
  const std::size_t draws = 100000;
  for (std::size_t driver : {3U, 60U}) {
    SCOPED_TRACE(testing::Message() << "driver " << driver);
    Rng rng = make_rng(12, driver);
    std::vector<double> counts(3, 0.0);
    for (std::size_t i = 0; i < draws; ++i) {
      const std::size_t l = population.sample_driver(driver, incentive, rng);
      ASSERT_LT(l, 3U);
      counts[l] += 1.0;
    }
    expect_binomial(counts, class_probabilities(classes[population.class_of_driver(driver)], incentive),
                    static_cast<double>(draws), "sample_driver");
  }
  Rng rng = make_rng(1, 1);
  EXPECT_THROW(static_cast<void>(population.sample_driver(100, incentive, rng)), std::out_of_range);
}

TEST(PopulationSampling, LargeUtilitiesStillSampleTheFavouredLocation) {
  // Incentive 1e5 gives utilities of about 1e6: exp overflows unless the sampler shifts by the maximum.
  const Population population = make_population(paper_classes());
  Population::Workspace ws = population.make_workspace();
  Rng rng = make_rng(3, 3);
  const std::vector<std::pair<std::vector<double>, std::size_t>> cases = {
      {{1e5, 0.0}, 0}, {{0.0, 1e5}, 1}, {{-1e5, -1e5}, 2}, {{1e5, -1e5}, 0}};
  for (const auto& [incentive, favoured] : cases) {
    for (int k = 0; k < 10; ++k) {
      std::vector<double> counts(6, 0.0);
      population.sample(incentive, rng, ws, counts);
      for (std::size_t l = 0; l < 3; ++l) {
        EXPECT_EQ(counts[l], l == favoured ? 20.0 : 0.0) << "electric at " << l << ", favoured " << favoured;
        EXPECT_EQ(counts[3 + l], l == favoured ? 80.0 : 0.0) << "combustion at " << l << ", favoured " << favoured;
      }
    }
    for (std::size_t driver : {0U, 99U}) EXPECT_EQ(population.sample_driver(driver, incentive, rng), favoured);
  }
}

TEST(RandomChoiceProbabilities, RowsAreUniformOnTheSimplex) {
  // Dirichlet(1, 1, 1): rows positive, summing to one, each entry with mean 1/3 and variance 1/18; the mean
  // of n rows is within 5 SE = 5 sqrt(1/18 / n) of 1/3 (see the top of the file).
  Rng rng = make_rng(21, 0);
  const std::size_t n = 20000;
  const auto p = ergopark::choice::random_choice_probabilities(n, 3, rng);
  ASSERT_EQ(p.size(), n * 3);
  std::vector<double> mean(3, 0.0);
  double below_a_tenth = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    double sum = 0.0;
    for (std::size_t l = 0; l < 3; ++l) {
      EXPECT_GT(p[c * 3 + l], 0.0);
      sum += p[c * 3 + l];
      mean[l] += p[c * 3 + l] / static_cast<double>(n);
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    below_a_tenth += p[c * 3] < 0.1 ? 1.0 : 0.0;
  }
  for (std::size_t l = 0; l < 3; ++l) EXPECT_NEAR(mean[l], 1.0 / 3.0, kStandardErrors * std::sqrt(1.0 / 18.0 / static_cast<double>(n)));
  // Beta(1, 2) marginal: P(p < 0.1) = 1 - 0.9^2 = 0.19 (a binomial count, 5 SE).
  expect_binomial({below_a_tenth, static_cast<double>(n) - below_a_tenth}, {0.19, 0.81}, static_cast<double>(n),
                  "p_0 < 0.1");
}

TEST(DrawLocation, DrawsWithTheGivenProbabilities) {
  Rng rng = make_rng(22, 0);
  const std::vector<double> p{0.1, 0.0, 0.65, 0.25};
  const std::size_t draws = 200000;
  std::vector<double> counts(4, 0.0);
  for (std::size_t i = 0; i < draws; ++i) counts[ergopark::choice::draw_location(p, rng)] += 1.0;
  EXPECT_EQ(counts[1], 0.0);
  expect_binomial(counts, p, static_cast<double>(draws), "draw_location");
  EXPECT_EQ(ergopark::choice::draw_location(std::vector<double>{1.0}, rng), 0U);
  EXPECT_EQ(ergopark::choice::draw_location(std::vector<double>{0.0, 0.0, 1.0}, rng), 2U);
}

// A heterogeneous class (mixed logit) of n drivers with incentive_weight_sd = 2 and bias_sd = 3, plus a
// homogeneous class of 10.
std::vector<DriverClass> mixed_classes(std::size_t n) {
  return {DriverClass{"mixed", n, {10.0, 10.0}, {-62.28, -66.0, -53.12}, 35.0, Taste{2.0, 3.0}, {}, {}},
          DriverClass{"plain", 10, {10.0, 10.0}, {-51.5, -61.0, -35.0}, 35.0, {}, {}, {}}};
}

TEST(PopulationTastes, HeterogeneousDriversHaveTheirOwnUtilities) {
  const std::size_t n = 4000;
  const Population population = make_population(mixed_classes(n));
  EXPECT_EQ(population.num_groups(), n + 1);
  EXPECT_EQ(population.num_drivers(), n + 10);
  EXPECT_EQ(population.class_of_driver(n - 1), 0U);
  EXPECT_EQ(population.class_of_driver(n), 1U);

  // U_1 = -62.28 + (10 + 2 z) pi_1, U_2 = -66 + (10 + 2 z) pi_2, U_City = -18.12 + 3 w with z, w ~ N(0, 1).
  const std::vector<double> incentive{1.0, 2.0};
  std::vector<double> z(n), w(n), u(3);
  std::set<double> distinct_city;
  for (std::size_t i = 0; i < n; ++i) {
    population.driver_utilities(i, incentive, u);
    z[i] = (u[0] - (-62.28 + 10.0)) / 2.0;
    const double z_from_suburb2 = (u[1] - (-66.0 + 20.0)) / 4.0;
    EXPECT_NEAR(z[i], z_from_suburb2, 1e-9) << "one money sensitivity z_i for all suburbs, driver " << i;
    w[i] = (u[2] - (35.0 - 53.12)) / 3.0;
    distinct_city.insert(u[2]);
  }
  EXPECT_EQ(distinct_city.size(), n);

  // Sample moments of n standard normals: the mean has SE 1/sqrt(n), the standard deviation ~1/sqrt(2n) and
  // the correlation 1/sqrt(n); each within 5 SE (see the top of the file).
  const double dn = static_cast<double>(n);
  const auto mean = [dn](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / dn; };
  const double mz = mean(z), mw = mean(w);
  double szz = 0.0, sww = 0.0, szw = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    szz += (z[i] - mz) * (z[i] - mz);
    sww += (w[i] - mw) * (w[i] - mw);
    szw += (z[i] - mz) * (w[i] - mw);
  }
  EXPECT_LE(std::abs(mz), kStandardErrors / std::sqrt(dn));
  EXPECT_LE(std::abs(mw), kStandardErrors / std::sqrt(dn));
  EXPECT_LE(std::abs(std::sqrt(szz / (dn - 1.0)) - 1.0), kStandardErrors / std::sqrt(2.0 * dn));
  EXPECT_LE(std::abs(std::sqrt(sww / (dn - 1.0)) - 1.0), kStandardErrors / std::sqrt(2.0 * dn));
  EXPECT_LE(std::abs(szw / std::sqrt(szz * sww)), kStandardErrors / std::sqrt(dn));

  // The homogeneous class keeps its class utilities exactly.
  for (std::size_t i = n; i < n + 10; ++i) {
    population.driver_utilities(i, incentive, u);
    EXPECT_DOUBLE_EQ(u[0], -51.5 + 10.0);
    EXPECT_DOUBLE_EQ(u[1], -61.0 + 20.0);
    EXPECT_DOUBLE_EQ(u[2], 0.0);
  }
}

TEST(PopulationTastes, TastesComeFromTheTasteGenerator) {
  const auto classes = mixed_classes(50);
  const Population a = make_population(classes, 1), b = make_population(classes, 1), c = make_population(classes, 2);
  const std::vector<double> incentive{1.0, 1.0};
  std::vector<double> ua(3), ub(3), uc(3);
  bool any_difference = false;
  for (std::size_t i = 0; i < 50; ++i) {
    a.driver_utilities(i, incentive, ua);
    b.driver_utilities(i, incentive, ub);
    c.driver_utilities(i, incentive, uc);
    EXPECT_EQ(ua, ub);
    any_difference = any_difference || ua != uc;
  }
  EXPECT_TRUE(any_difference);
}

TEST(PopulationTastes, SamplingAHeterogeneousClassAveragesTheDriversLogits) {
  // Each driver is its own group of one; a class's count at l over S steps has mean S sum_i p_i(l) and
  // variance S sum_i p_i(l) (1 - p_i(l)) (independent Bernoulli draws with different p): 5 SE as above.
  const std::size_t n = 2000, steps = 300;
  const auto classes = mixed_classes(n);
  const Population population = make_population(classes);
  const std::vector<double> incentive{4.4, 4.8};
  std::vector<double> mean(3, 0.0), variance(3, 0.0), u(3), p(3);
  for (std::size_t i = 0; i < n; ++i) {
    population.driver_utilities(i, incentive, u);
    ergopark::choice::logit_probabilities(u, p);
    for (std::size_t l = 0; l < 3; ++l) {
      mean[l] += static_cast<double>(steps) * p[l];
      variance[l] += static_cast<double>(steps) * p[l] * (1.0 - p[l]);
    }
  }
  Rng rng = make_rng(6, 0);
  const auto total = sample_many(population, incentive, steps, rng, {n, 10});
  for (std::size_t l = 0; l < 3; ++l)
    EXPECT_LE(std::abs(total[l] - mean[l]), kStandardErrors * std::sqrt(variance[l]))
        << "location " << l << ": observed " << total[l] << ", expected " << mean[l];
  // Tastes matter: the class mean driver's logit is not what the heterogeneous class does.
  const auto mean_driver = class_probabilities(classes[0], incentive);
  double distance = 0.0;
  for (std::size_t l = 0; l < 3; ++l) distance += std::abs(mean[l] / static_cast<double>(steps * n) - mean_driver[l]);
  EXPECT_GT(distance, 0.05);
}

}  // namespace
