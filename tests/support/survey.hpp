#pragma once
// A stated-preference survey made by ergopark's own population (tests of `ergopark estimate` against
// the classes that made the choices): a scenario whose class `car` is the truth, the model that
// estimates it, and the survey itself.
#include "choice/population.hpp"
#include "estimate/data_table.hpp"
#include "random/random.hpp"

#include <fmt/format.h>

#include <array>
#include <string>
#include <vector>

namespace ergopark::test {

// Two suburbs and the City; the class `car` is the truth the choices are simulated from:
// relative to the City (utility -0.5, bias 0.5), north -1 and south -1.5, and 0.8 utils per unit paid.
inline const char* kScenario = R"(name: transfer
plant: {type: abstract}
city: city
suburbs:
  - {name: north, reference: 30, controller: {type: lag, alpha: 0, beta: 0.9, kappa: 0.01}, filter: {type: delay, steps: 1}}
  - {name: south, reference: 20, controller: {type: lag, alpha: 0, beta: 0.9, kappa: 0.01}, filter: {type: delay, steps: 1}}
classes:
  # commuters by car
  - name: car
    count: 100
    bias: 0.5
    incentive_weight: 0.8   # utils per unit
    utility: {north: -1, south: -1.5, city: -0.5}
  - {name: van, count: 10, bias: 0, incentive_weight: 1, utility: {north: 0, south: 0, city: 0}}
ensemble: {runs: 10, steps: 10, seed: 1}
)";
inline constexpr std::array<double, 3> kTruth{-1.0, -1.5, -0.8};  // ASC_N, ASC_S, B_PAY (the utility of a unit paid)

// A stated-preference survey of the class: each row one driver's choice at incentives PI1, PI2 drawn
// uniformly on [0, 2], through the population's own sampling.
inline const char* kModel = R"(choice: C
parameters: {ASC_N: 0, ASC_S: 0, B_PAY: 0}
alternatives:
  - {name: n, id: 1, utility: {ASC_N: 1, B_PAY: -PI1}}
  - {name: s, id: 2, utility: {ASC_S: 1, B_PAY: -PI2}}
  - {name: c, id: 3, utility: {}}
)";

// Row n is driver n % drivers (its ID), whose tastes (if the class has a spread) are its own on every row.
inline estimate::DataTable survey(const choice::DriverClass& truth, std::uint64_t sample, int rows) {
  random::Rng taste = random::make_rng(7, sample);
  const std::vector<choice::DriverClass> classes{truth};
  const choice::Population population(classes, taste);
  random::Rng rng = random::make_rng(2026, sample);
  std::string data = "ID C PI1 PI2\n";
  for (int n = 0; n < rows; ++n) {
    const std::array<double, 2> offer{2.0 * random::uniform01(rng), 2.0 * random::uniform01(rng)};
    const std::size_t driver = static_cast<std::size_t>(n) % population.num_drivers();
    const std::size_t l = population.sample_driver(driver, offer, rng);
    data += fmt::format("{} {} {} {}\n", driver, l + 1, offer[0], offer[1]);
  }
  return estimate::parse_table(data, "survey.dat");
}

}  // namespace ergopark::test
