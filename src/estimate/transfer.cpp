#include "estimate/transfer.hpp"

#include "estimate/data_table.hpp"
#include "scenario/input_error.hpp"
#include "scenario/rewrite.hpp"
#include "scenario/scenario.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace ergopark::estimate {
namespace {

using scenario::InputError;
using scenario::Problem;

[[noreturn]] void bad_option(const std::string& option, const std::string& message) {
  throw InputError({Problem{"command line", 0, 0, option, message}});
}

// `cost` over the parameters: its value at theta, and the parameters it depends on.
class CostExpression {
 public:
  CostExpression(const ModelSpec& model, const std::string& expression) : values_(model.parameters.size()) {
    try {
      for (std::size_t k = 0; k < values_.size(); ++k) parser_.DefineVar(model.parameters[k].name, &values_[k]);
      parser_.SetExpr(expression);
      parser_.Eval();
    } catch (const mu::Parser::exception_type& e) {
      std::vector<std::string> names;
      for (const auto& p : model.parameters) names.push_back(p.name);
      bad_option("--cost", fmt::format("'{}': {} (expected an expression of the parameters: {})", expression,
                                       e.GetMsg(), fmt::join(names, ", ")));
    }
  }
  double at(const Eigen::VectorXd& theta) {
    for (std::size_t k = 0; k < values_.size(); ++k) values_[k] = theta(static_cast<Eigen::Index>(k));
    return parser_.Eval();
  }
  // d cost / d theta_k by central differences (the expression is usually linear: exact then).
  double derivative(Eigen::VectorXd theta, std::size_t k) {
    const auto i = static_cast<Eigen::Index>(k);
    const double h = 1e-6 * std::max(1.0, std::abs(theta(i))), centre = theta(i);
    theta(i) = centre + h;
    const double up = at(theta);
    theta(i) = centre - h;
    return (up - at(theta)) / (2.0 * h);
  }

 private:
  std::vector<double> values_;
  mu::Parser parser_;
};

// The alternative of each location.
std::vector<std::size_t> mapped_alternatives(const ModelSpec& model, const TransferSpec& spec,
                                             const std::vector<std::string>& locations) {
  std::vector<std::string> alternatives;
  for (const auto& a : model.alternatives) alternatives.push_back(a.name);
  std::vector<int> source(locations.size(), -1);
  for (const auto& [alternative, location] : spec.map) {
    const auto a = std::find(alternatives.begin(), alternatives.end(), alternative);
    if (a == alternatives.end())
      bad_option("--map", fmt::format("'{}' is not an alternative of {} (expected one of {})", alternative, model.file,
                                      fmt::join(alternatives, ", ")));
    const auto l = std::find(locations.begin(), locations.end(), location);
    if (l == locations.end())
      bad_option("--map", fmt::format("'{}' is not a location of the scenario (expected one of {})", location, fmt::join(locations, ", ")));
    int& s = source[static_cast<std::size_t>(l - locations.begin())];
    if (s >= 0) bad_option("--map", fmt::format("{} is mapped twice ({} and {})", location, alternatives[static_cast<std::size_t>(s)], alternative));
    s = static_cast<int>(a - alternatives.begin());
  }
  std::vector<std::size_t> out;
  for (std::size_t l = 0; l < locations.size(); ++l) {
    if (source[l] < 0)
      bad_option("--map", fmt::format("no alternative is mapped to {} (every location needs one: --map ALTERNATIVE={})",
                                      locations[l], locations[l]));
    out.push_back(static_cast<std::size_t>(source[l]));
  }
  return out;
}

std::string number(double x) { return fmt::format("{:.6g}", x); }

// A class's lines in the rewritten scenario: its name and count kept, the rest from the estimate.
std::string class_lines(const YAML::Node& original, const estimate::TransferredClass& t, const std::vector<std::string>& locations) {
  std::string out = "name: " + scenario::flow_yaml(original["name"]) + "\ncount: " + scenario::flow_yaml(original["count"]) +
                    "\nbias: 0\nincentive_weight: " + number(t.incentive_weight) + "\n";
  if (t.incentive_weight_sd > 0.0) out += "taste: {incentive_weight_sd: " + number(t.incentive_weight_sd) + "}\n";
  out += "attributes:\n";
  const auto flow = [](const std::vector<std::pair<std::string, double>>& values) {
    std::string m;
    for (const auto& [name, value] : values) m += (m.empty() ? "" : ", ") + name + ": " + number(value);
    return "{" + m + "}";
  };
  for (std::size_t l = 0; l < locations.size(); ++l) out += "  " + locations[l] + ": " + flow(t.attributes[l]) + "\n";
  return out + "weights: " + flow(t.weights) + "\n";
}

}  // namespace

void check_transfer(const ModelSpec& model, const DataTable& table, const TransferSpec& spec,
                    const std::vector<std::string>& locations) {
  if (!model.linear_in_parameters())
    bad_option("--scenario", fmt::format("{} has a scale or an estimated Box-Cox exponent: its utilities are no sums of "
                                         "parameter x attribute, which a scenario's classes are", model.file));
  mapped_alternatives(model, spec, locations);
  CostExpression{model, spec.cost};
  for (const auto& [column, value] : spec.at)
    if (table.find(column) < 0) bad_option("--at", fmt::format("'{}' is not a column of {}", column, table.file));
}

TransferredClass transfer(const ModelSpec& model, const DataTable& table, const Design& design, const Results& results,
                          const TransferSpec& spec, const std::vector<std::string>& locations) {
  const std::vector<std::size_t> source = mapped_alternatives(model, spec, locations);
  const std::size_t K = model.parameters.size(), J = design.alternatives, N = design.observations();
  Eigen::VectorXd theta(static_cast<Eigen::Index>(K));
  for (std::size_t k = 0; k < K; ++k) theta(static_cast<Eigen::Index>(k)) = results.fit.parameters[k].value;
  std::map<std::size_t, const RandomCoefficient*> random;
  for (const auto& r : model.random) random[r.mean] = &r;

  TransferredClass c;
  const Eigen::MatrixXd x = regressors_at(model, table, design, spec.at);
  std::vector<bool> used(K, false);
  for (std::size_t l = 0; l < locations.size(); ++l) {
    const std::size_t j = source[l];
    double total = 0.0;
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(K));
    for (std::size_t n = 0; n < N; ++n)
      if (design.available[n * J + j]) {
        const double w = design.weight(static_cast<Eigen::Index>(n));
        total += w;
        sum += w * x.row(static_cast<Eigen::Index>(n * J + j));
      }
    if (!(total > 0.0))
      bad_option("--map", fmt::format("{} is available in none of the observations kept: it has no utility to transfer to {}",
                                      model.alternatives[j].name, locations[l]));
    std::vector<std::pair<std::string, double>> attributes;
    for (std::size_t k = 0; k < K; ++k) {
      const bool in_utility = std::any_of(model.alternatives[j].utility.begin(), model.alternatives[j].utility.end(),
                                          [&](const Term& t) { return t.parameter == k; });
      if (!in_utility) continue;
      attributes.emplace_back(model.parameters[k].name, sum(static_cast<Eigen::Index>(k)) / total);
      used[k] = true;
    }
    c.attributes.push_back(std::move(attributes));
  }
  for (std::size_t k = 0; k < K; ++k) {
    if (!used[k]) continue;
    double weight = theta(static_cast<Eigen::Index>(k));
    if (const auto r = random.find(k); r != random.end() && r->second->distribution == Distribution::lognormal) {
      const double s = theta(static_cast<Eigen::Index>(r->second->spread));
      weight = std::exp(weight + 0.5 * s * s);
    }
    c.weights.emplace_back(model.parameters[k].name, weight);
  }

  CostExpression cost(model, spec.cost);
  const double paid = cost.at(theta);
  if (!(paid < 0.0))
    bad_option("--cost", fmt::format("'{}' is {:.6g} at the estimates: expected the utility of one unit of money paid, "
                                     "which is negative (a cost coefficient, e.g. B_COST / 100 for costs in hundreds)",
                                     spec.cost, paid));
  c.incentive_weight = -paid;
  for (const auto& r : model.random) {
    const std::string& name = model.parameters[r.mean].name;
    const double spread = theta(static_cast<Eigen::Index>(r.spread));
    const double slope = cost.derivative(theta, r.mean);
    if (slope != 0.0 && r.distribution == Distribution::normal) {
      c.incentive_weight_sd = std::hypot(c.incentive_weight_sd, slope * spread);
      continue;
    }
    if (used[r.mean] || slope != 0.0)
      c.not_carried.push_back(fmt::format("{}'s {} spread ({} = {:.4g}): the class has {}'s mean only", name,
                                          estimate::name(r.distribution), model.parameters[r.spread].name, spread,
                                          name));
  }
  return c;
}

std::string scenario_text(const scenario::Scenario& s, const std::vector<bool>& chosen, const TransferredClass& t,
                          const std::string& comment, const std::string& currency) {
  const std::vector<std::string> locations = s.location_names();
  const std::string file = s.path.string();
  std::string text = scenario::with_list_items(s.source, file, "classes", [&](std::size_t c, const YAML::Node& node) {
    return chosen[c] ? std::optional<std::string>(class_lines(node, t, locations)) : std::nullopt;
  });
  if (!currency.empty()) text = scenario::with_top_level_scalar(text, file, "currency", currency, "classes");
  return scenario::with_comment_block(text, file, scenario::kEstimationBlock, comment);
}

}  // namespace ergopark::estimate
