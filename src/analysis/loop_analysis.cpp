#include "analysis/loop_analysis.hpp"


#include "choice/response.hpp"
#include "design/mean_field.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

namespace ergopark::analysis {
namespace {

double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

// One value per suburb, or with many suburbs the largest in magnitude and where: 300 suburbs' full lists
// made check's report 2.6 MB (check --json keeps them all).
constexpr std::size_t kListedSuburbs = 8;
// `skip`: a suburb left out of the largest (a row of J's own diagonal entry, given apart).
std::string per_suburb(const std::vector<double>& values, const std::vector<std::string>& suburbs, int digits,
                       const char* separator = " / ", std::optional<std::size_t> skip = std::nullopt) {
  if (values.size() <= kListedSuburbs) return fmt::format("{:.{}g}", fmt::join(values, separator), digits);
  std::size_t largest = skip == 0 ? 1 : 0;
  for (std::size_t j = 0; j < values.size(); ++j)
    if (j != skip && std::abs(values[j]) > std::abs(values[largest])) largest = j;
  return fmt::format("largest{} {:.{}g} ({} of {} suburbs)", skip ? " other" : "", values[largest], digits,
                     suburbs.at(largest), values.size());
}

}  // namespace

std::string format_poles(const Eigen::VectorXcd& poles, int digits) {
  std::vector<std::string> out;
  for (const std::complex<double>& p : poles)
    out.push_back(std::abs(p.imag()) < 1e-12 ? fmt::format("{:.{}g}", p.real(), digits)
                                             : fmt::format("{:.{}g}{:+.{}g}i", p.real(), digits, p.imag(), digits));
  return out.empty() ? "none (static gain)" : fmt::format("{}", fmt::join(out, ", "));
}

std::vector<ModelErrorEffect> model_error_effects(const scenario::Scenario& s, std::span<const double> incentive,
                                                  const design::LoopAnalysis& loop, double utility) {
  const std::size_t m = s.suburbs.size();
  const Eigen::VectorXd model = choice::expected_occupancy(s.population(), incentive).head(static_cast<Eigen::Index>(m));
  const auto effect = [&](std::string what, std::size_t location, double by) {
    std::vector<choice::DriverClass> wrong = s.classes;
    for (auto& c : wrong) c.attribute_utility[location] += by;
    const Eigen::VectorXd d =
        choice::expected_occupancy(s.population(wrong), incentive).head(static_cast<Eigen::Index>(m)) - model;
    ModelErrorEffect e{std::move(what), std::vector<double>(d.begin(), d.end()), {}};
    if (loop.stable) {
      const Eigen::VectorXd left = -loop.steady_error * d;  // e = S d, and y - r = -e at rest
      e.closed_loop.assign(left.begin(), left.end());
    }
    return e;
  };
  std::vector<ModelErrorEffect> out;
  out.push_back(effect(fmt::format("the City liked {:g} more by every class", utility), m, utility));
  for (std::size_t j = 0; j < m; ++j)
    out.push_back(effect(fmt::format("{} liked {:g} less by every class", s.suburbs[j].name, utility), j, -utility));
  return out;
}

std::vector<std::string> format_model_errors(const design::LoopAnalysis& loop, const std::vector<ModelErrorEffect>& effects,
                                             double utility, const std::vector<std::string>& suburbs) {
  std::vector<std::string> out;
  out.push_back(loop.stable ? fmt::format("Model error (occupancy minus reference at rest, linearised; a model wrong by {:g} "
                                          "util): the loop leaves at most {:.3g} % of any model error",
                                          utility, 100.0 * loop.steady_error_bound())
                            : fmt::format("Model error (occupancy minus reference; a model wrong by {:g} util): the loop "
                                          "is unstable, it does not settle",
                                          utility));
  for (const auto& e : effects)
    out.push_back(fmt::format("  {}: at a constant pi* {}; {}", e.what, per_suburb(e.open_loop, suburbs, 3),
                              e.closed_loop.empty() ? std::string("no steady state")
                                                    : "this loop " + per_suburb(e.closed_loop, suburbs, 2)));
  return out;
}

LoopReport analyse_loop(const scenario::Scenario& s, double model_error_utility) {
  const choice::Population population = s.population();
  std::vector<loop::SuburbControl> controls;
  LoopReport r{design::operating_point(population, s.references(), s.incentive_limits()), {}, {}, true, {}, model_error_utility, {}, {}, {}};
  for (const auto& sub : s.suburbs) {
    controls.push_back(sub.control);
    const control::StateSpace& c = sub.control.controller.system();
    r.theorem_precondition = r.theorem_precondition && c.is_stable() && sub.control.filter.is_stable();
    if (std::abs(c.spectral_radius() - 1.0) < 1e-12 && sub.control.filter.is_stable()) r.integrators.push_back(sub.name);
  }
  r.loop = design::analyse(controls, r.point.jacobian(), r.point.covariance());
  if (!r.loop.stable) r.swing = design::mean_field_swing(s.feedback_loop(), population);
  r.model_errors = model_error_effects(s, r.point.incentive, r.loop, model_error_utility);
  // The response at pi* has each class's expected choices already: as shares of its drivers.
  const Eigen::MatrixXd& expected = r.point.response.class_expected;
  for (Eigen::Index c = 0; c < expected.rows(); ++c) {
    const Eigen::RowVectorXd x = expected.row(c) / expected.row(c).sum();
    r.class_shares.emplace_back(x.begin(), x.end());
    if (x.maxCoeff() >= kAllOrNothing || x(x.size() - 1) <= 1.0 - kAllOrNothing)
      r.all_or_nothing.push_back(population.class_names()[static_cast<std::size_t>(c)]);
  }
  return r;
}

std::string loop_verdict(const design::LoopAnalysis& a, const std::vector<double>& swing) {
  if (!a.stable)
    return fmt::format("UNSTABLE (spectral radius {:.3g}): the loop herds, all-or-nothing swings of about +-{:.0f} "
                       "vehicles from step to step",
                       a.spectral_radius, max_of(swing));
  return fmt::format("stable, predicted spread {:.2f} times the floor, settling ~{} steps", a.spread_ratio(),
                     *a.settling_steps);
}

std::string format_report(const scenario::Scenario& s, const LoopReport& r) {
  std::string out;
  const auto J = r.point.jacobian();
  const std::vector<double> floor = r.point.binomial_floor();
  out += "Closed loop, linearised at the operating point pi* (where the logit's expected occupancy meets every "
         "reference):\n";
  for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const auto& sub = s.suburbs[j];
    const double gain = sub.control.controller.system().feedthrough() * J(jj, jj);
    const bool unreachable = std::find(r.point.unreachable.begin(), r.point.unreachable.end(), j) != r.point.unreachable.end();
    out += fmt::format("  {}: pi* = {:.4g} {}{}; sensitivity dE[y]/dpi = {:.4g} vehicles per {} (row of J: {}); "
                       "loop gain {:.3g}\n",
                       sub.name, r.point.incentive[j], s.money_unit(),
                       unreachable ? fmt::format(" (reference {} UNREACHABLE within the limits: E[y] = {:.4g})",
                                                 sub.control.reference, r.point.response.expected(jj))
                                   : "",
                       J(jj, jj), s.currency.empty() ? "unit" : s.currency,
                       per_suburb(std::vector<double>(J.row(jj).begin(), J.row(jj).end()), s.suburb_names(), 3, ", ", j),
                       gain);
    out += fmt::format("    binomial floor {:.3g} vehicles; predicted error std {}\n", floor[j],
                       r.loop.stable ? fmt::format("{:.3g} ({:.2f}x the floor), occupancy std {:.3g}", r.loop.error_std[j],
                                                   r.loop.error_std[j] / floor[j], r.loop.occupancy_std[j])
                                     : fmt::format("unbounded in the linearisation; mean-field swing +-{:.3g}",
                                                   r.swing[j]));
  }
  out += fmt::format("  closed-loop poles: {}\n", format_poles(r.loop.poles, 4));
  const std::vector<std::string> locations = s.location_names();
  out += "Choices at pi*, by class (expected shares):\n";
  for (std::size_t c = 0; c < r.class_shares.size(); ++c) {
    std::vector<std::string> shares;
    for (std::size_t l = 0; l < locations.size(); ++l)
      shares.push_back(fmt::format("{} {:.1f} %", locations[l], 100.0 * r.class_shares[c][l]));
    const bool extreme = std::find(r.all_or_nothing.begin(), r.all_or_nothing.end(), s.classes[c].name) != r.all_or_nothing.end();
    out += fmt::format("  {}: {}{}\n", s.classes[c].name, fmt::join(shares, ", "), extreme ? " (all-or-nothing)" : "");
  }
  out += fmt::format("Theorem 1 precondition (every controller and filter stable): {}\n",
                     r.theorem_precondition ? "holds: the loop converges in distribution to a unique invariant measure"
                                            : "does NOT hold: convergence to a unique invariant measure is not guaranteed");
  if (!r.integrators.empty())
    out += fmt::format("  ({}: an integrator, pole at 1: no steady error from a model error, traded knowingly for "
                       "Theorem 1's guarantee; the linearised loop below says whether it settles)\n",
                       fmt::join(r.integrators, ", "));
  out += fmt::format("Linearised closed loop: {}\n", loop_verdict(r.loop, r.swing));
  if (!r.loop.stable)
    out += "  (Theorem 1's invariant measure is then a herding one; `ergopark tune` designs gains that hold the "
           "references)\n";
  for (const auto& line : format_model_errors(r.loop, r.model_errors, r.model_error_utility, s.suburb_names()))
    out += line + "\n";
  out += "Policies (ensemble/run --policy NAME; compare runs them all):\n";
  for (const auto& p : s.policies)
    out += fmt::format("  {}: {}; {}\n", p.name, p.policy->describe(),
                       p.policy->linear_time_invariant() ? "LTI: Theorem 1 covers it (with stable blocks)"
                                                         : "not LTI: Theorem 1 does not cover it");
  if (!s.events.empty()) out += fmt::format("Events at steps {}\n", fmt::join(s.events.steps, ", "));
  return out;
}

nlohmann::json report_json(const scenario::Scenario& s, const LoopReport& r) {
  nlohmann::json suburbs = nlohmann::json::array();
  const auto J = r.point.jacobian();
  const std::vector<double> floor = r.point.binomial_floor();
  for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const auto& sub = s.suburbs[j];
    nlohmann::json e{{"name", sub.name},
                     {"reference", sub.control.reference},
                     {"operating_incentive", r.point.incentive[j]},
                     {"expected_occupancy", r.point.response.expected(jj)},
                     {"reachable", std::find(r.point.unreachable.begin(), r.point.unreachable.end(), j) ==
                                       r.point.unreachable.end()},
                     {"jacobian_row", std::vector<double>(J.row(jj).begin(), J.row(jj).end())},
                     {"loop_gain", sub.control.controller.system().feedthrough() * J(jj, jj)},
                     {"binomial_floor", floor[j]},
                     {"controller_poles_stable", sub.control.controller.system().is_stable()},
                     {"filter_stable", sub.control.filter.is_stable()}};
    if (r.loop.stable) {
      e["predicted_error_std"] = r.loop.error_std[j];
      e["predicted_occupancy_std"] = r.loop.occupancy_std[j];
      e["predicted_spread_ratio"] = r.loop.error_std[j] / floor[j];
    } else {
      e["mean_field_swing"] = r.swing[j];
    }
    suburbs.push_back(std::move(e));
  }
  nlohmann::json poles = nlohmann::json::array();
  for (const std::complex<double>& p : r.loop.poles) poles.push_back({p.real(), p.imag()});
  nlohmann::json loop{{"stable", r.loop.stable}, {"spectral_radius", r.loop.spectral_radius}, {"poles", poles}};
  if (r.loop.stable) {
    loop["spread_ratio"] = r.loop.spread_ratio();
    loop["settling_steps"] = *r.loop.settling_steps;
    loop["steady_error_bound"] = r.loop.steady_error_bound();
  }
  nlohmann::json model_errors = nlohmann::json::array();
  for (const auto& e : r.model_errors)
    model_errors.push_back({{"what", e.what}, {"utility", r.model_error_utility}, {"feedforward_alone", e.open_loop},
                            {"closed_loop", e.closed_loop}});
  nlohmann::json policies = nlohmann::json::array();
  for (const auto& p : s.policies)
    policies.push_back({{"name", p.name}, {"describe", p.policy->describe()}, {"lti", p.policy->linear_time_invariant()}});
  nlohmann::json shares = nlohmann::json::object();
  for (std::size_t c = 0; c < r.class_shares.size(); ++c) {
    nlohmann::json by_location = nlohmann::json::object();
    for (std::size_t j = 0; j < s.suburbs.size(); ++j) by_location[s.suburbs[j].name] = r.class_shares[c][j];
    by_location[s.city] = r.class_shares[c].back();
    shares[s.classes[c].name] = by_location;
  }
  return {{"scenario", s.name},
          {"money_unit", s.money_unit()},
          {"class_shares_at_operating_point", shares},
          {"all_or_nothing_classes", r.all_or_nothing},
          {"policies", policies},
          {"event_steps", s.events.steps},
          {"theorem1_precondition", r.theorem_precondition},
          {"integrators", r.integrators},
          {"model_errors", model_errors},
          {"linearised_loop", loop},
          {"suburbs", suburbs}};
}

}  // namespace ergopark::analysis
