#pragma once
// Estimated tastes as a scenario's driver class (`ergopark estimate ... --scenario S.yaml --map
// train=suburb1 ...`). Each of the scenario's locations takes the utility of the alternative mapped to
// it, as named attributes with weights, so that the class chooses among its locations as the estimated
// logit chooses among those alternatives (alternatives left unmapped drop out without changing the
// others' odds: the logit's independence of irrelevant alternatives):
//
//   attributes[l][k] = alternative a(l)'s regressor of parameter k (the sum of its terms), averaged over
//                      the observations where a(l) is available, with their weights; the columns of
//                      `at` set to their values first (e.g. GA=0: no travel pass)
//   weights[k]       = parameter k's estimate (a random coefficient's mean: exp(mu + s^2 / 2) if lognormal)
//   incentive_weight = -cost, `cost` being the utility of one unit of money paid, an expression of the
//                      parameters (B_COST / 100 when the data's costs are in hundreds): an incentive pi at
//                      a suburb counts as its cost lowered by pi, and money is then in the data's currency
//   incentive_weight_sd = |d cost / d mean| * spread for a normal random coefficient in `cost`
//   bias             = 0 (the City's constants are among its attributes)
//
// So the class at offer 0 has the estimated utilities at those mean regressors. Spreads of other
// random coefficients have no place in a scenario's tastes (which vary the money weight and the City's
// bias) and are named in `not_carried`.
#include "estimate/estimation.hpp"
#include "estimate/model.hpp"

#include <string>
#include <utility>
#include <vector>

namespace ergopark::scenario {
struct Scenario;
}

namespace ergopark::estimate {

struct DataTable;

struct TransferSpec {
  std::vector<std::pair<std::string, std::string>> map;  // alternative -> location
  std::string cost;                                      // the utility of one unit of money paid
  std::vector<std::pair<std::string, double>> at;        // column -> value, before averaging
};

struct TransferredClass {
  // Per location (in the order given), (attribute, value): the parameters of the mapped alternative's terms.
  std::vector<std::vector<std::pair<std::string, double>>> attributes;
  std::vector<std::pair<std::string, double>> weights;  // every attribute's weight, in the model's order
  double incentive_weight = 0.0, incentive_weight_sd = 0.0;
  std::vector<std::string> not_carried;  // what of the estimate the class cannot hold, in words
};

// `locations`: the scenario's suburbs then its City. What can be checked before estimating: throws
// scenario::InputError naming the option for a model that is not linear in its parameters (a scale, an
// estimated Box-Cox exponent: --scenario), an unknown alternative or location, a location mapped
// twice or not at all (--map), a cost expression that does not compile over the parameters (--cost), a
// column the table lacks (--at).
void check_transfer(const ModelSpec& model, const DataTable& table, const TransferSpec& spec,
                    const std::vector<std::string>& locations);

// The class, from the estimate. Throws scenario::InputError naming the option
// as check_transfer does, and for a cost that is not negative at the estimates (money paid must be a
// loss: --cost), an alternative available nowhere (--map), or a regressor not finite at the `at`
// values (the data file's line).
TransferredClass transfer(const ModelSpec& model, const DataTable& table, const Design& design,
                          const Results& results, const TransferSpec& spec, const std::vector<std::string>& locations);

// The text of scenario s with its chosen classes (per class) given `t`: name and count kept, bias 0,
// the incentive weight (and its spread), the attributes and weights; the rest of the file byte for
// byte, as `tune` rewrites one. `comment` (lines starting with "#") goes above the classes, and
// `currency` (when given) into the top-level key.
std::string scenario_text(const scenario::Scenario& s, const std::vector<bool>& chosen, const TransferredClass& t,
                          const std::string& comment, const std::string& currency);

}  // namespace ergopark::estimate
