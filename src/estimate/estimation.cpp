#include "estimate/estimation.hpp"

#include "estimate/likelihood.hpp"
#include "estimate/mixed_logit.hpp"
#include "scenario/input_error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cmath>
#include <map>

namespace ergopark::estimate {
namespace {

using scenario::InputError;
using scenario::Problem;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double two_sided_p(double t) { return std::erfc(std::abs(t) / std::sqrt(2.0)); }

// Throws InputError naming the parameters along which the negative Hessian of the free parameters is
// singular (relative to its largest eigenvalue).
void check_identified(const ModelSpec& model, const std::vector<std::size_t>& free, const Eigen::MatrixXd& negative_hessian) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(negative_hessian);
  const Eigen::VectorXd values = eig.eigenvalues();
  const double largest = values.cwiseAbs().maxCoeff();
  if (values.size() == 0 || values(0) > 1e-9 * largest) return;
  const Eigen::VectorXd direction = eig.eigenvectors().col(0);
  std::vector<std::string> names;
  const Parameter* first = nullptr;
  for (Eigen::Index a = 0; a < direction.size(); ++a)
    if (std::abs(direction(a)) > 0.1) {
      const Parameter& p = model.parameters[free[static_cast<std::size_t>(a)]];
      names.push_back(p.name);
      if (!first) first = &p;
    }
  throw InputError({Problem{model.file, first->place.line, first->place.column, first->place.key,
                            names.size() == 1
                                ? fmt::format("{} is not identified: the log-likelihood does not change with it (the "
                                              "Hessian is singular); fix it or give it a utility term", names[0])
                                : fmt::format("{} are not identified together: the log-likelihood does not change along "
                                              "a combination of them (the Hessian is singular); fix one of them",
                                              fmt::join(names, ", "))}});
}

Fit fit_model(const ModelSpec& model, const Likelihood& f, const Eigen::VectorXd& start, const OptimiserSettings& settings) {
  const auto began = std::chrono::steady_clock::now();
  Fit fit;
  std::vector<std::size_t> free;
  for (std::size_t k = 0; k < model.parameters.size(); ++k)
    if (!model.parameters[k].fixed) free.push_back(k);
  const auto restricted = [&](const Eigen::MatrixXd& h) {
    Eigen::MatrixXd r(static_cast<Eigen::Index>(free.size()), static_cast<Eigen::Index>(free.size()));
    for (std::size_t a = 0; a < free.size(); ++a)
      for (std::size_t b = 0; b < free.size(); ++b)
        r(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) =
            h(static_cast<Eigen::Index>(free[a]), static_cast<Eigen::Index>(free[b]));
    return r;
  };
  // The linear logit's singularities are structural (a parameter in no utility, collinear regressors):
  // found at the start already, before Newton wanders along them. Not so with a scale: at zero
  // coefficients the utilities it multiplies are 0, and so its derivatives, wherever the optimum is.
  if (f.concave()) check_identified(model, free, -restricted(f.evaluate(start, Need::hessian).hessian));
  fit.optimiser = maximise(f, model.parameters, start, settings);
  const Eigen::VectorXd& theta = fit.optimiser.theta;
  const Eigen::MatrixXd negative = -restricted(fit.optimiser.hessian);
  check_identified(model, free, negative);
  const Eigen::MatrixXd& scores = fit.optimiser.scores;
  Eigen::MatrixXd s(scores.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t a = 0; a < free.size(); ++a) s.col(static_cast<Eigen::Index>(a)) = scores.col(static_cast<Eigen::Index>(free[a]));
  fit.covariance = negative.inverse();
  fit.robust_covariance = fit.covariance * (s.transpose() * s) * fit.covariance;
  const auto correlation = [](const Eigen::MatrixXd& c) {
    const Eigen::VectorXd sd = c.diagonal().cwiseSqrt();
    return Eigen::MatrixXd(c.array() / (sd * sd.transpose()).array());
  };
  fit.correlation = correlation(fit.covariance);
  fit.robust_correlation = correlation(fit.robust_covariance);
  std::size_t a = 0;
  for (std::size_t k = 0; k < model.parameters.size(); ++k) {
    const Parameter& p = model.parameters[k];
    ParameterEstimate e;
    e.name = p.name;
    e.value = theta(static_cast<Eigen::Index>(k));
    e.fixed = p.fixed;
    e.at_bound = !p.fixed && (e.value <= p.lower || e.value >= p.upper);
    if (!p.fixed) {
      const auto aa = static_cast<Eigen::Index>(a++);
      fit.estimated.push_back(p.name);
      e.std_err = std::sqrt(fit.covariance(aa, aa));
      e.robust_std_err = std::sqrt(fit.robust_covariance(aa, aa));
      e.t = e.value / e.std_err;
      e.robust_t = e.value / e.robust_std_err;
      e.p = two_sided_p(e.t);
      e.robust_p = two_sided_p(e.robust_t);
    }
    fit.parameters.push_back(e);
  }
  fit.seconds = seconds_since(began);
  return fit;
}

// The log-likelihood of a constant for every alternative but the first (maximised: with availability
// varying by observation there is no closed form).
double constants_only(const Design& design) {
  Design c = design;
  const std::size_t J = design.alternatives, N = design.observations();
  c.parameters = J - 1;
  c.scale.resize(0, 0);
  c.boxcox.clear();
  c.x = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(N * J), static_cast<Eigen::Index>(J - 1));
  for (std::size_t n = 0; n < N; ++n)
    for (std::size_t j = 1; j < J; ++j) c.x(static_cast<Eigen::Index>(n * J + j), static_cast<Eigen::Index>(j - 1)) = 1.0;
  std::vector<Parameter> constants(J - 1);
  const LogitLikelihood f(c);
  return maximise(f, constants, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(J - 1))).value;
}

std::vector<Share> shares(const ModelSpec& model, const Design& d, const Eigen::MatrixXd& p) {
  const std::size_t J = d.alternatives;
  std::map<std::optional<double>, std::vector<Share>> by;
  const auto add = [&](std::optional<double> segment, std::size_t n) {
    auto& rows = by[segment];
    if (rows.empty())
      for (const auto& a : model.alternatives) rows.push_back({segment, a.name, 0.0, 0.0, 0.0});
    const double w = d.weight(static_cast<Eigen::Index>(n));
    for (std::size_t j = 0; j < J; ++j) {
      rows[j].observations += w;
      rows[j].predicted += w * p(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(j));
      if (d.chosen[n] == static_cast<int>(j)) rows[j].observed += w;
    }
  };
  for (std::size_t n = 0; n < d.observations(); ++n) {
    add(std::nullopt, n);
    if (!d.segment.empty()) add(d.segment[n], n);
  }
  std::vector<Share> out;
  for (auto& [segment, rows] : by)
    for (Share& s : rows) {
      s.observed /= s.observations;
      s.predicted /= s.observations;
      out.push_back(s);
    }
  return out;
}

}  // namespace

Results estimate(const ModelSpec& model, const Design& design, const EstimationSettings& settings) {
  const auto began = std::chrono::steady_clock::now();
  Results r;
  r.observations = design.observations();
  r.individuals = design.individuals();
  r.excluded = design.excluded;
  r.rows = r.observations + r.excluded;
  r.weighted = !model.weight.empty();
  r.panel = !model.panel.empty();
  r.segment = settings.segment;
  Eigen::VectorXd start(static_cast<Eigen::Index>(model.parameters.size()));
  for (std::size_t k = 0; k < model.parameters.size(); ++k) start(static_cast<Eigen::Index>(k)) = model.parameters[k].start;
  std::unique_ptr<Likelihood> f;
  if (!model.mixed()) {
    r.model = "multinomial logit";
    f = std::make_unique<LogitLikelihood>(design);
    r.fit = fit_model(model, *f, start, {});
  } else {
    std::vector<std::string> random;
    for (const auto& c : model.random)
      random.push_back(fmt::format("{} {}({}, {})", model.parameters[c.mean].name, name(c.distribution),
                                   model.parameters[c.mean].name, model.parameters[c.spread].name));
    r.model = fmt::format("mixed logit: {}{}", fmt::join(random, ", "), r.panel ? " (panel: draws per individual)" : "");
    // Simulated or integrated, the likelihood's noise floor is far above the logit's: a relative
    // gradient of 1e-6 moves the log-likelihood by less than 1e-6.
    const OptimiserSettings mixed{1e-6, 500};
    // Started from the logit with each random coefficient at its mean (the spreads held at their start
    // values): that costs milliseconds, and the mixed logit's optimum is usually near it.
    std::vector<Parameter> held = model.parameters;
    for (const auto& c : model.random) held[c.spread].fixed = true;
    start = maximise(LogitLikelihood(design), held, start).theta;
    if (model.integration.method == IntegrationMethod::simulation) {
      // A quarter of the draws first: it starts the full estimation near its optimum, and the
      // difference between the two shows the simulation error.
      Integration fewer = model.integration;
      fewer.draws = std::max<std::size_t>(2, model.integration.draws / 4);
      const MixedLikelihood coarse(model, design, fewer, settings.threads);
      r.fewer_draws = fit_model(model, coarse, start, mixed);
      r.fewer_draws_count = fewer.draws;
      start = r.fewer_draws->optimiser.theta;
      r.draws = model.integration.draws;
    }
    auto m = std::make_unique<MixedLikelihood>(model, design, model.integration, settings.threads);
    r.integration = m->describe();
    f = std::move(m);
    r.fit = fit_model(model, *f, start, mixed);
  }
  r.final_log_likelihood = r.fit.optimiser.value;
  r.null_log_likelihood = null_log_likelihood(design);
  r.constants_log_likelihood = constants_only(design);
  r.estimated = r.fit.estimated.size();
  const double K = static_cast<double>(r.estimated), N = static_cast<double>(r.observations);
  r.rho_square = 1.0 - r.final_log_likelihood / r.null_log_likelihood;
  r.adjusted_rho_square = 1.0 - (r.final_log_likelihood - K) / r.null_log_likelihood;
  r.rho_square_constants = 1.0 - r.final_log_likelihood / r.constants_log_likelihood;
  r.aic = 2.0 * K - 2.0 * r.final_log_likelihood;
  r.bic = K * std::log(N) - 2.0 * r.final_log_likelihood;
  r.shares = shares(model, design, f->probabilities(r.fit.optimiser.theta));
  r.seconds = seconds_since(began);
  return r;
}

}  // namespace ergopark::estimate
