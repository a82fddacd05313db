#include "estimate/model.hpp"

#include "estimate/data_table.hpp"
#include "scenario/input_error.hpp"
#include "scenario/yaml_reader.hpp"

#include <fmt/format.h>
#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace ergopark::estimate {
namespace {

using scenario::Diagnostics;
using scenario::InputError;
using scenario::MapReader;
using scenario::Problem;

Place place_of(const YAML::Node& node, std::string key) {
  const YAML::Mark m = node.Mark();
  const bool known = !m.is_null() && m.line >= 0;
  return {known ? m.line + 1 : 0, known ? m.column + 1 : 0, std::move(key)};
}

// An expression's text: a YAML scalar (a number is an expression too).
std::optional<std::string> expression(MapReader& r, std::string_view key, bool required) {
  const YAML::Node n = r.child(key, required);
  if (!n.IsDefined()) return std::nullopt;
  if (!n.IsScalar() || n.Scalar().empty()) {
    r.report(key, "expected an expression over the data's columns, found " + scenario::describe(n));
    return std::nullopt;
  }
  return n.Scalar();
}

void read_parameters(Diagnostics& d, const YAML::Node& node, ModelSpec& m) {
  if (!node.IsMap() || node.size() == 0) {
    d.report(node.Mark(), "parameters", "expected a mapping of parameter names to start values or {start, lower, upper, fixed}");
    return;
  }
  for (const auto& entry : node) {
    Parameter p;
    p.name = entry.first.Scalar();
    const std::string key = "parameters." + p.name;
    p.place = place_of(entry.first, key);
    if (const auto start = scenario::as_number(entry.second)) {
      p.start = *start;
    } else {
      MapReader r(d, entry.second, key);
      p.start = r.number("start", false).value_or(0.0);
      p.lower = r.number("lower", false).value_or(p.lower);
      p.upper = r.number("upper", false).value_or(p.upper);
      p.fixed = r.boolean("fixed", false).value_or(false);
      r.check("upper", p.lower <= p.start && p.start <= p.upper, "lower <= start <= upper", p.start);
      r.finish();
    }
    m.parameters.push_back(std::move(p));
  }
}

std::optional<std::size_t> parameter_named(Diagnostics& d, const ModelSpec& m, const YAML::Node& where,
                                           const std::string& key, const std::string& name) {
  const int k = m.find(name);
  if (k < 0) {
    d.report(where.Mark(), key, fmt::format("'{}' is not a parameter (expected one of `parameters:`)", name));
    return std::nullopt;
  }
  return static_cast<std::size_t>(k);
}

// A mapping of parameters to expressions: a utility's terms (a term may be {boxcox: EXPRESSION, lambda:
// PARAMETER}) or the scale's (plain expressions only).
std::vector<Term> read_terms(Diagnostics& d, const YAML::Node& node, const std::string& key, const ModelSpec& m,
                             bool allow_boxcox) {
  std::vector<Term> terms;
  for (const auto& term : node) {
    const std::string tkey = key + "." + term.first.Scalar();
    const auto k = parameter_named(d, m, term.first, tkey, term.first.Scalar());
    Term t{k.value_or(0), "", place_of(term.second, tkey)};
    if (allow_boxcox && term.second.IsMap()) {
      MapReader r(d, term.second, tkey);
      const auto x = expression(r, "boxcox", true);
      const auto lambda = r.text("lambda", true);
      r.finish();
      if (!x || !lambda) continue;
      t.expression = *x;
      t.place = place_of(term.second["boxcox"], tkey + ".boxcox");
      const auto l = parameter_named(d, m, term.second["lambda"], tkey + ".lambda", *lambda);
      if (!l) continue;
      t.lambda = static_cast<int>(*l);
    } else if (!term.second.IsScalar() || term.second.Scalar().empty()) {
      d.report(term.second.Mark(), tkey,
               fmt::format("expected an expression over the data's columns{}, found {}",
                           allow_boxcox ? " or {boxcox: EXPRESSION, lambda: PARAMETER}" : "", scenario::describe(term.second)));
      continue;
    } else {
      t.expression = term.second.Scalar();
    }
    if (k) terms.push_back(std::move(t));
  }
  return terms;
}

void read_random(Diagnostics& d, const YAML::Node& node, ModelSpec& m) {
  if (!node.IsMap()) {
    d.report(node.Mark(), "random", "expected a mapping of parameters to {distribution, spread}");
    return;
  }
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar(), key = "random." + name;
    MapReader r(d, entry.second, key);
    const auto mean = parameter_named(d, m, entry.first, key, name);
    const auto spread_name = r.text("spread", true);
    const auto distribution = r.text("distribution", true);
    r.finish();
    if (!mean || !spread_name || !distribution) continue;
    const auto spread = parameter_named(d, m, entry.second["spread"], key + ".spread", *spread_name);
    RandomCoefficient c;
    if (*distribution == "normal") c.distribution = Distribution::normal;
    else if (*distribution == "lognormal") c.distribution = Distribution::lognormal;
    else if (*distribution == "uniform") c.distribution = Distribution::uniform;
    else {
      d.report(entry.second["distribution"].Mark(), key + ".distribution",
               fmt::format("expected normal, lognormal or uniform, found '{}'", *distribution));
      continue;
    }
    if (!spread) continue;
    c.mean = *mean;
    c.spread = *spread;
    m.random.push_back(c);
  }
}

void read_integration(Diagnostics& d, const YAML::Node& node, ModelSpec& m) {
  MapReader r(d, node, "integration");
  const auto method = r.text("method", true).value_or("quadrature");
  Integration& in = m.integration;
  if (method == "quadrature") {
    in.method = IntegrationMethod::quadrature;
    in.tolerance = r.number("tolerance", false).value_or(in.tolerance);
    r.check("tolerance", in.tolerance > 0.0 && in.tolerance < 1e-2, "a relative tolerance in (0, 0.01)", in.tolerance);
  } else if (method == "simulation") {
    in.method = IntegrationMethod::simulation;
    in.draws = r.count("draws", false, {2, 1'000'000, "draws per individual"}).value_or(in.draws);
    in.seed = r.count("seed", false, io::kSeed).value_or(1);
    const auto sequence = r.text("sequence", false).value_or("halton");
    if (sequence == "mlhs")
      in.sequence = Sequence::mlhs;
    else if (sequence != "halton")
      r.report("sequence", fmt::format("expected halton or mlhs, found '{}'", sequence));
  } else {
    r.report("method", fmt::format("expected quadrature or simulation, found '{}'", method));
  }
  r.finish();
}

}  // namespace

const char* name(Distribution d) {
  switch (d) {
    case Distribution::normal: return "normal";
    case Distribution::lognormal: return "lognormal";
    case Distribution::uniform: return "uniform";
  }
  return "?";
}

BoxCox boxcox(double x, double lambda) {
  if (x == 0.0) return {0.0, 0.0, 0.0};
  const double l = std::log(x), u = lambda * l;
  if (std::abs(u) < 0.5) {
    // The series value = l sum_{k>=1} u^(k-1) / k!, d1 = l^2 sum_{k>=2} (k-1) u^(k-2) / k!,
    // d2 = l^3 sum_{k>=3} (k-1)(k-2) u^(k-3) / k!: the closed forms below cancel catastrophically as
    // u = lambda l -> 0. 30 terms: 0.5^27 / 30! is far below rounding.
    double value = 0.0, d1 = 0.0, d2 = 0.0, factorial = 1.0, u1 = 1.0, u2 = 0.0, u3 = 0.0;  // u^(k-1), ^(k-2), ^(k-3)
    for (int k = 1; k <= 30; ++k) {
      factorial /= k;
      value += u1 * factorial;
      d1 += (k - 1) * u2 * factorial;
      d2 += (k - 1) * (k - 2) * u3 * factorial;
      u3 = u2;
      u2 = u1;
      u1 *= u;
    }
    return {l * value, l * l * d1, l * l * l * d2};
  }
  const double xl = std::exp(u);
  return {(xl - 1.0) / lambda, (l * xl * lambda - (xl - 1.0)) / (lambda * lambda),
          (l * l * xl * lambda * lambda - 2.0 * l * xl * lambda + 2.0 * (xl - 1.0)) / (lambda * lambda * lambda)};
}

int ModelSpec::find(const std::string& name) const {
  for (std::size_t k = 0; k < parameters.size(); ++k)
    if (parameters[k].name == name) return static_cast<int>(k);
  return -1;
}

ModelSpec parse_model(const std::string& text, const std::string& file) {
  YAML::Node root = scenario::load_document(text, file);  // mutable: see parse_scenario
  Diagnostics d(file);
  ModelSpec m;
  m.file = file;
  MapReader r(d, root, "");
  m.choice = r.text("choice", true).value_or("");
  if (r.has("choice")) m.choice_place = place_of(root["choice"], "choice");
  m.exclude = expression(r, "exclude", false).value_or("");
  if (r.has("exclude")) m.exclude_place = place_of(root["exclude"], "exclude");
  m.panel = r.text("panel", false).value_or("");
  if (r.has("panel")) m.panel_place = place_of(root["panel"], "panel");
  m.weight = expression(r, "weight", false).value_or("");
  if (r.has("weight")) m.weight_place = place_of(root["weight"], "weight");
  if (const YAML::Node p = r.child("parameters", true); p.IsDefined()) read_parameters(d, p, m);
  if (const YAML::Node p = r.child("random", false); p.IsDefined()) read_random(d, p, m);
  if (const YAML::Node p = r.child("integration", false); p.IsDefined()) read_integration(d, p, m);
  if (const YAML::Node p = r.child("scale", false); p.IsDefined()) {
    if (!p.IsMap() || p.size() == 0)
      d.report(p.Mark(), "scale", "expected a mapping of parameters to expressions (the scale is their sum of products), found " +
                                      scenario::describe(p));
    else
      m.scale = read_terms(d, p, "scale", m, false);
  }
  const YAML::Node alternatives = r.child("alternatives", true);
  if (alternatives.IsDefined() && (!alternatives.IsSequence() || alternatives.size() < 2))
    d.report(alternatives.Mark(), "alternatives", "expected a list of at least two alternatives");
  else if (alternatives.IsDefined()) {
    std::map<double, std::string> ids;
    for (std::size_t j = 0; j < alternatives.size(); ++j) {
      const std::string key = fmt::format("alternatives[{}]", j);
      MapReader a(d, alternatives[j], key);
      Alternative alt;
      alt.name = a.text("name", true).value_or("");
      alt.id = a.number("id", true).value_or(0.0);
      if (a.has("id") && !ids.emplace(alt.id, alt.name).second)
        a.report("id", fmt::format("id {} is also {}'s", alt.id, ids[alt.id]));
      alt.available = expression(a, "available", false).value_or("1");
      if (a.has("available")) alt.available_place = place_of(alternatives[j]["available"], key + ".available");
      const YAML::Node u = a.child("utility", true);
      if (u.IsDefined() && !u.IsMap()) a.report("utility", "expected a mapping of parameters to expressions");
      else if (u.IsDefined()) alt.utility = read_terms(d, u, key + ".utility", m, true);
      a.finish();
      m.alternatives.push_back(std::move(alt));
    }
  }
  r.finish();
  bool boxcox = false;  // with an exponent estimated (a fixed one makes a term linear)
  for (const auto& a : m.alternatives)
    for (const Term& t : a.utility) boxcox = boxcox || (t.lambda >= 0 && !m.parameters[static_cast<std::size_t>(t.lambda)].fixed);
  if (m.mixed() && (boxcox || !m.scale.empty()))
    d.report(root["random"].Mark(), "random",
             fmt::format("random coefficients do not combine with {} yet: the mixed logit's utilities are linear",
                         m.scale.empty() ? "Box-Cox terms" : "a scale"));
  if (m.mixed() && m.integration.method == IntegrationMethod::quadrature && m.random.size() > 2)
    d.report(root["random"].Mark(), "random",
             fmt::format("quadrature integrates one or two random coefficients, found {}; use integration: "
                         "{{method: simulation}}", m.random.size()));
  d.throw_if_any();
  return m;
}

ModelSpec read_model(const std::string& path) {
  return parse_model(scenario::read_input_file(path, "cannot read the model file"), path);
}

namespace {

// The table's columns as muParser variables; each expression is compiled once (to muParser's bytecode)
// and evaluated row by row. Not in muParser's bulk mode: Debian builds it with OpenMP, whose spinning
// pool of every core cost 10x the evaluation itself beside another busy process (and competes with the
// mixed logit's own threads); a row of Swissmetro's expressions takes well under a microsecond.
class Evaluator {
 public:
  Evaluator(const DataTable& table, const ModelSpec& model) : table_(table), model_(model), row_(table.names.size()) {
    for (std::size_t c = 0; c < row_.size(); ++c) parser_.DefineVar(table.names[c], &row_[c]);
  }

  // The expression's value on every row of the table.
  std::vector<double> evaluate(const std::string& expression, const Place& place) {
    std::vector<double> out(table_.rows());
    try {
      parser_.SetExpr(expression);
      for (std::size_t r = 0; r < out.size(); ++r) {
        for (std::size_t c = 0; c < row_.size(); ++c) row_[c] = table_.columns[c][r];
        out[r] = parser_.Eval();
      }
    } catch (const mu::Parser::exception_type& e) {
      const std::string token = e.GetToken();
      const bool unknown = e.GetCode() == mu::ecUNASSIGNABLE_TOKEN && table_.find(token) < 0;
      const int column = place.column > 0 ? place.column + static_cast<int>(e.GetPos()) : 0;
      throw InputError({Problem{model_.file, place.line, column, place.key,
                                unknown ? fmt::format("'{}' is not a column of {}", token, table_.file)
                                        : fmt::format("expression '{}': {}", expression, e.GetMsg())}});
    }
    return out;
  }

 private:
  const DataTable& table_;
  const ModelSpec& model_;
  std::vector<double> row_;  // the variables' values: the row being evaluated
  mu::Parser parser_;
};

int column_of(const DataTable& table, const ModelSpec& model, const std::string& name, const Place& place) {
  const int c = table.find(name);
  if (c < 0)
    throw InputError({Problem{model.file, place.line, place.column, place.key,
                              fmt::format("'{}' is not a column of {}", name, table.file)}});
  return c;
}

[[noreturn]] void bad_cell(const DataTable& table, std::size_t row, int column, std::string message) {
  throw InputError({Problem{table.file, table.lines[row], table.cell_columns[row][static_cast<std::size_t>(column)], "",
                            std::move(message)}});
}

// A Box-Cox term whose exponent is fixed is a regressor like any other (the log of a cost: lambda 0);
// one whose exponent is estimated makes the utility nonlinear in it.
bool estimated_boxcox(const ModelSpec& model, const Term& t) {
  return t.lambda >= 0 && !model.parameters[static_cast<std::size_t>(t.lambda)].fixed;
}

// A regressor that is not a number (or, for Box-Cox, negative) on a row: bad data, named there.
[[noreturn]] void bad_value(const DataTable& table, std::size_t row, const ModelSpec& model, const Term& term, double v,
                            const char* expected) {
  throw InputError({Problem{table.file, table.lines[row], 1, "",
                            fmt::format("{} ({}:{}) is {} on this row{}", term.expression, model.file, term.place.line, v,
                                        expected)}});
}

}  // namespace

Design make_design(const ModelSpec& model, const DataTable& table, const std::string& segment) {
  Evaluator eval(table, model);
  const std::size_t rows = table.rows(), J = model.alternatives.size(), K = model.parameters.size();
  const int choice = column_of(table, model, model.choice, model.choice_place);
  const int panel = model.panel.empty() ? -1 : column_of(table, model, model.panel, model.panel_place);
  const int seg = segment.empty() ? -1 : table.find(segment);
  if (!segment.empty() && seg < 0)
    throw InputError({Problem{"command line", 0, 0, "--segment", fmt::format("'{}' is not a column of {}", segment, table.file)}});

  std::vector<double> weights;
  if (!model.weight.empty()) weights = eval.evaluate(model.weight, model.weight_place);
  std::vector<double> exclude(rows, 0.0);
  if (!model.exclude.empty()) exclude = eval.evaluate(model.exclude, model.exclude_place);
  std::vector<std::vector<double>> available(J);
  // regressors[j][t]: alternative j's t-th utility term on every row.
  std::vector<std::vector<std::vector<double>>> regressors(J);
  for (std::size_t j = 0; j < J; ++j) {
    const Alternative& a = model.alternatives[j];
    available[j] = eval.evaluate(a.available, a.available_place);
    for (const Term& t : a.utility) regressors[j].push_back(eval.evaluate(t.expression, t.place));
  }
  std::vector<std::vector<double>> scale;
  for (const Term& t : model.scale) scale.push_back(eval.evaluate(t.expression, t.place));

  // Individuals in the order they first appear; each one's rows in the file's order.
  std::vector<std::size_t> kept;
  std::map<double, std::size_t> individual_of;
  std::vector<std::vector<std::size_t>> by_individual;
  for (std::size_t r = 0; r < rows; ++r) {
    if (exclude[r] != 0.0) continue;
    const double id = panel >= 0 ? table.columns[static_cast<std::size_t>(panel)][r] : static_cast<double>(r);
    const auto [it, fresh] = individual_of.emplace(id, by_individual.size());
    if (fresh) by_individual.emplace_back();
    by_individual[it->second].push_back(r);
  }
  Design d;
  d.alternatives = J;
  d.parameters = K;
  d.individual_start.push_back(0);
  for (const auto& rs : by_individual) {
    kept.insert(kept.end(), rs.begin(), rs.end());
    d.individual_start.push_back(kept.size());
  }
  const std::size_t N = kept.size();
  d.excluded = rows - N;
  if (N == 0)
    throw InputError({Problem{model.file, model.exclude_place.line, model.exclude_place.column, "exclude",
                              fmt::format("excludes every one of the {} rows of {}", rows, table.file)}});
  d.x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(N * J), static_cast<Eigen::Index>(K));
  d.available.assign(N * J, 0);
  d.chosen.assign(N, -1);
  d.weight = Eigen::VectorXd::Ones(static_cast<Eigen::Index>(N));
  d.rows.resize(N);
  if (!scale.empty()) d.scale = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(K));
  const auto estimated_exponent = [&](const Term& t) { return estimated_boxcox(model, t); };
  for (std::size_t j = 0; j < J; ++j)
    for (const Term& t : model.alternatives[j].utility)
      if (estimated_exponent(t))
        d.boxcox.push_back({j, t.parameter, static_cast<std::size_t>(t.lambda), Eigen::VectorXd(static_cast<Eigen::Index>(N))});
  // A regressor, scale term or Box-Cox argument that is not finite (or, Box-Cox, negative) on a row.

  for (std::size_t n = 0; n < N; ++n) {
    const std::size_t r = kept[n];
    d.rows[n] = static_cast<int>(r);
    if (seg >= 0) d.segment.push_back(table.columns[static_cast<std::size_t>(seg)][r]);
    std::size_t b = 0;  // this row's Box-Cox term
    for (std::size_t j = 0; j < J; ++j) {
      const double av = available[j][r];
      if (!std::isfinite(av))
        throw InputError({Problem{table.file, table.lines[r], 1, "", fmt::format("{}'s availability ({}, {}) is {}",
                                  model.alternatives[j].name, model.alternatives[j].available, model.file, av)}});
      d.available[n * J + j] = av != 0.0;
      for (std::size_t t = 0; t < regressors[j].size(); ++t) {
        const Term& term = model.alternatives[j].utility[t];
        const double v = regressors[j][t][r];
        if (!std::isfinite(v)) bad_value(table, r, model, term, v, "");
        if (term.lambda >= 0 && v < 0.0) bad_value(table, r, model, term, v, ": Box-Cox needs 0 or more");
        double& x = d.x(static_cast<Eigen::Index>(n * J + j), static_cast<Eigen::Index>(term.parameter));
        if (term.lambda < 0) x += v;
        else if (!estimated_exponent(term)) x += boxcox(v, model.parameters[static_cast<std::size_t>(term.lambda)].start).value;
        else d.boxcox[b++].x(static_cast<Eigen::Index>(n)) = v;  // d.boxcox is in this order: by alternative, then term
      }
    }
    for (std::size_t t = 0; t < scale.size(); ++t) {
      const double v = scale[t][r];
      if (!std::isfinite(v)) bad_value(table, r, model, model.scale[t], v, "");
      d.scale(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(model.scale[t].parameter)) += v;
    }
    const double id = table.columns[static_cast<std::size_t>(choice)][r];
    for (std::size_t j = 0; j < J; ++j)
      if (model.alternatives[j].id == id) d.chosen[n] = static_cast<int>(j);
    if (d.chosen[n] < 0) {
      std::string ids;
      for (const auto& a : model.alternatives) ids += fmt::format("{}{} ({})", ids.empty() ? "" : ", ", a.id, a.name);
      bad_cell(table, r, choice, fmt::format("{} = {} is no alternative's id (expected one of {})", model.choice, id, ids));
    }
    if (!d.available[n * J + static_cast<std::size_t>(d.chosen[n])])
      bad_cell(table, r, choice, fmt::format("{} = {}: the chosen alternative {} is not available ({} is 0)", model.choice,
                                             id, model.alternatives[static_cast<std::size_t>(d.chosen[n])].name,
                                             model.alternatives[static_cast<std::size_t>(d.chosen[n])].available));
    if (!weights.empty()) {
      const double w = weights[r];
      if (!(w >= 0.0))
        throw InputError({Problem{table.file, table.lines[r], 1, "",
                                  fmt::format("the weight {} is {} on this row: expected 0 or more", model.weight, w)}});
      d.weight(static_cast<Eigen::Index>(n)) = w;
    }
  }
  if (!weights.empty()) {
    const double total = d.weight.sum();
    if (!(total > 0.0))
      throw InputError({Problem{model.file, model.weight_place.line, model.weight_place.column, "weight",
                                "every weight of the rows kept is 0"}});
    d.weight *= static_cast<double>(N) / total;  // WESML: weights rescaled to sum to the sample size
  }
  return d;
}

Eigen::MatrixXd regressors_at(const ModelSpec& model, const DataTable& table, const Design& design,
                              const std::vector<std::pair<std::string, double>>& at) {
  DataTable set = table;
  for (const auto& [name, value] : at) {
    const int c = set.find(name);
    if (c < 0) throw InputError({Problem{"command line", 0, 0, "--at", fmt::format("'{}' is not a column of {}", name, table.file)}});
    std::fill(set.columns[static_cast<std::size_t>(c)].begin(), set.columns[static_cast<std::size_t>(c)].end(), value);
  }
  Evaluator eval(set, model);
  const std::size_t N = design.observations(), J = design.alternatives;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(N * J), static_cast<Eigen::Index>(design.parameters));
  for (std::size_t j = 0; j < J; ++j)
    for (const Term& term : model.alternatives[j].utility) {
      const std::vector<double> v = eval.evaluate(term.expression, term.place);
      for (std::size_t n = 0; n < N; ++n) {
        const auto r = static_cast<std::size_t>(design.rows[n]);
        if (!std::isfinite(v[r])) bad_value(set, r, model, term, v[r], "");
        if (term.lambda >= 0 && v[r] < 0.0) bad_value(set, r, model, term, v[r], ": Box-Cox needs 0 or more");
        // A fixed exponent only (a model with an estimated one is no sum of parameter x regressor).
        x(static_cast<Eigen::Index>(n * J + j), static_cast<Eigen::Index>(term.parameter)) +=
            term.lambda < 0 ? v[r] : boxcox(v[r], model.parameters[static_cast<std::size_t>(term.lambda)].start).value;
      }
    }
  return x;
}

bool ModelSpec::linear_in_parameters() const {
  for (const auto& a : alternatives)
    for (const Term& t : a.utility)
      if (estimated_boxcox(*this, t)) return false;
  return scale.empty();
}

}  // namespace ergopark::estimate
