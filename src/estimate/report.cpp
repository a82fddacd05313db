#include "estimate/report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace ergopark::estimate {
namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

std::string cell(double v, const char* format = "{:.4g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : "-";
}

std::string parameter_table(const Fit& fit) {
  std::string t = "| name | value | std err | t-test | p-value | robust std err | robust t-test | robust p-value |\n"
                  "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& p : fit.parameters)
    t += fmt::format("| {}{} | {:.6g} | {} | {} | {} | {} | {} | {} |\n", p.name,
                     p.fixed ? " (fixed)" : p.at_bound ? " (at a bound)" : "", p.value, cell(p.std_err), cell(p.t, "{:.2f}"),
                     cell(p.p, "{:.3g}"), cell(p.robust_std_err), cell(p.robust_t, "{:.2f}"), cell(p.robust_p, "{:.3g}"));
  return t;
}

nlohmann::json fit_json(const Fit& fit) {
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& p : fit.parameters)
    parameters[p.name] = {{"estimate", p.value},          {"fixed", p.fixed},
                          {"at_bound", p.at_bound},       {"std_err", number(p.std_err)},
                          {"t_test", number(p.t)},        {"p_value", number(p.p)},
                          {"robust_std_err", number(p.robust_std_err)}, {"robust_t_test", number(p.robust_t)},
                          {"robust_p_value", number(p.robust_p)}};
  const auto matrix = [](const Eigen::MatrixXd& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index a = 0; a < m.rows(); ++a) {
      nlohmann::json row = nlohmann::json::array();
      for (Eigen::Index b = 0; b < m.cols(); ++b) row.push_back(number(m(a, b)));
      rows.push_back(row);
    }
    return rows;
  };
  const OptimiserResult& o = fit.optimiser;
  return {{"parameters", parameters},
          {"estimated", fit.estimated},
          {"correlation", matrix(fit.correlation)},
          {"robust_correlation", matrix(fit.robust_correlation)},
          {"covariance", matrix(fit.covariance)},
          {"robust_covariance", matrix(fit.robust_covariance)},
          {"convergence",
           {{"converged", o.converged}, {"iterations", o.iterations}, {"evaluations", o.evaluations},
            {"relative_gradient", o.relative_gradient}, {"gradient_norm", o.gradient.norm()}, {"message", o.message}}},
          {"seconds", fit.seconds}};
}

}  // namespace

std::string markdown_report(const Results& r, const ReportSources& sources) {
  std::string md = fmt::format("# Estimation: {}\n\nData `{}`, model `{}`.\n\n", r.model, sources.data, sources.model);
  if (!r.integration.empty()) md += fmt::format("Integration: {}.\n\n", r.integration);
  md += "| statistic | value |\n|---|---:|\n";
  const auto row = [&](const std::string& name, const std::string& value) { md += fmt::format("| {} | {} |\n", name, value); };
  row("rows read", fmt::format("{}", r.rows));
  row("rows excluded", fmt::format("{}", r.excluded));
  row("observations", fmt::format("{}", r.observations));
  if (r.panel) row("individuals", fmt::format("{}", r.individuals));
  if (r.weighted) row("weights", "WESML, rescaled to sum to the observations");
  row("parameters estimated", fmt::format("{}", r.estimated));
  row("final log likelihood", fmt::format("{:.3f}", r.final_log_likelihood));
  row("log likelihood at zero (equal shares of the available)", fmt::format("{:.3f}", r.null_log_likelihood));
  row("log likelihood, constants only", fmt::format("{:.3f}", r.constants_log_likelihood));
  row("likelihood ratio test against zero", fmt::format("{:.3f}", -2.0 * (r.null_log_likelihood - r.final_log_likelihood)));
  row("rho-square", fmt::format("{:.4f}", r.rho_square));
  row("adjusted rho-square", fmt::format("{:.4f}", r.adjusted_rho_square));
  row("rho-square against constants only", fmt::format("{:.4f}", r.rho_square_constants));
  row("AIC", fmt::format("{:.2f}", r.aic));
  row("BIC", fmt::format("{:.2f}", r.bic));
  const OptimiserResult& o = r.fit.optimiser;
  row("iterations (evaluations)", fmt::format("{} ({})", o.iterations, o.evaluations));
  row("gradient norm", fmt::format("{:.3g}", o.gradient.norm()));
  row("convergence", fmt::format("{}{}", o.converged ? "" : "NOT CONVERGED: ", o.message));
  row("estimation time", fmt::format("{:.2f} s", r.fit.seconds));
  md += "\n## Estimates\n\n" + parameter_table(r.fit);
  md += fmt::format("\nRobust standard errors are the sandwich H^-1 B H^-1 (B: the outer products of the individuals' "
                    "scores), as Biogeme's{}; p-values are two-sided.\n",
                    r.weighted ? " without weights (with them Biogeme's B is sum w g g^T, frequency weights' formula; "
                                 "this is WESML's, sum w^2 g g^T)"
                               : "");
  md += "\n## Correlation of the estimates (robust)\n\n|  |";
  for (const auto& n : r.fit.estimated) md += " " + n + " |";
  md += "\n|---|";
  for (std::size_t a = 0; a < r.fit.estimated.size(); ++a) md += "---:|";
  md += "\n";
  for (std::size_t a = 0; a < r.fit.estimated.size(); ++a) {
    md += "| " + r.fit.estimated[a] + " |";
    for (std::size_t b = 0; b < r.fit.estimated.size(); ++b)
      md += fmt::format(" {:.3f} |", r.fit.robust_correlation(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)));
    md += "\n";
  }
  if (r.fewer_draws) {
    md += fmt::format("\n## Simulation error: {} against {} draws\n\n"
                      "| name | {} draws | {} draws | change | change / robust std err |\n|---|---:|---:|---:|---:|\n",
                      r.fewer_draws_count, r.draws, r.fewer_draws_count, r.draws);
    for (std::size_t k = 0; k < r.fit.parameters.size(); ++k) {
      const auto& a = r.fewer_draws->parameters[k];
      const auto& b = r.fit.parameters[k];
      if (b.fixed) continue;
      md += fmt::format("| {} | {:.6g} | {:.6g} | {:+.3g} | {:+.2f} |\n", b.name, a.value, b.value, b.value - a.value,
                        (b.value - a.value) / b.robust_std_err);
    }
    md += fmt::format("\nFinal log likelihood {:.3f} with {} draws, {:.3f} with {}.\n", r.fewer_draws->optimiser.value,
                      r.fewer_draws_count, r.final_log_likelihood, r.draws);
  }
  md += "\n## Shares, observed and predicted\n\n| segment | alternative | observed | predicted |\n|---|---|---:|---:|\n";
  for (const auto& s : r.shares)
    md += fmt::format("| {} | {} | {:.4f} | {:.4f} |\n", s.segment ? fmt::format("{} = {:g}", r.segment, *s.segment) : "all",
                      s.alternative, s.observed, s.predicted);
  return md;
}

std::string json_report(const Results& r, const ReportSources& sources) {
  nlohmann::json j = fit_json(r.fit);
  j["model"] = r.model;
  j["data"] = sources.data;
  j["model_file"] = sources.model;
  if (!r.integration.empty()) j["integration"] = r.integration;
  j["rows"] = r.rows;
  j["excluded"] = r.excluded;
  j["observations"] = r.observations;
  j["individuals"] = r.individuals;
  j["weighted"] = r.weighted;
  j["final_log_likelihood"] = r.final_log_likelihood;
  j["null_log_likelihood"] = r.null_log_likelihood;
  j["constants_log_likelihood"] = r.constants_log_likelihood;
  j["rho_square"] = r.rho_square;
  j["adjusted_rho_square"] = r.adjusted_rho_square;
  j["rho_square_constants"] = r.rho_square_constants;
  j["aic"] = r.aic;
  j["bic"] = r.bic;
  j["parameters_estimated"] = r.estimated;
  j["seconds"] = r.seconds;
  if (r.fewer_draws) {
    j["draws"] = r.draws;
    j["fewer_draws"] = fit_json(*r.fewer_draws);
    j["fewer_draws"]["draws"] = r.fewer_draws_count;
    j["fewer_draws"]["final_log_likelihood"] = r.fewer_draws->optimiser.value;
  }
  nlohmann::json shares = nlohmann::json::array();
  for (const auto& s : r.shares)
    shares.push_back({{"segment", s.segment ? nlohmann::json(*s.segment) : nlohmann::json()}, {"alternative", s.alternative},
                      {"observed", s.observed}, {"predicted", s.predicted}, {"observations", s.observations}});
  j["shares"] = shares;
  if (!r.segment.empty()) j["segment"] = r.segment;
  return j.dump(2) + "\n";
}

std::string shares_csv(const Results& r) {
  std::string csv = "segment,alternative,observed,predicted,observations\n";
  for (const auto& s : r.shares)
    csv += fmt::format("{},{},{},{},{}\n", s.segment ? fmt::format("{}={:g}", r.segment, *s.segment) : "all", s.alternative,
                       s.observed, s.predicted, s.observations);
  return csv;
}

}  // namespace ergopark::estimate
