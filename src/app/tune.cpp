#include "app/tune.hpp"

#include "analysis/loop_analysis.hpp"
#include "app/arguments.hpp"
#include "app/inputs.hpp"
#include "app/output_paths.hpp"
#include "io/atomic_write.hpp"
#include "scenario/input_error.hpp"
#include "scenario/rewrite.hpp"
#include "sumo/plant_factory.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <filesystem>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;
using scenario::InputError;
using scenario::Problem;

// What the design starts from: the plant's sensitivity and noise at its operating point.
struct PlantModel {
  std::vector<double> operating_incentive;  // pi*
  Eigen::MatrixXd jacobian, covariance;      // M x M
  std::string source;                        // how it was obtained, for the comment block
  std::vector<std::string> probes;           // identification: one line per probing day
};

PlantModel logit_model(const analysis::LoopReport& r) {
  return {r.point.incentive, r.point.jacobian(), r.point.covariance(), "the drivers' logit model", {}};
}

// Probes the SUMO plant: day 0 is the paper's random initial choice and is discarded; days 1..D offer
// pi* + a_j s_jk with signs s_jk = (-1)^popcount(k & (j + 1)), columns 1..M of a Sylvester Hadamard
// matrix (orthogonal for D a power of two, a full factorial of the signs for M = 2 and D = 4), and
// a_j chosen to move suburb j by about three binomial floors (or 10 % of its reference). A least-squares
// fit y_j = y0_j + sum_m J_jm (pi_m - pi*_m) gives the realised sensitivity; one Newton step on the fit
// moves the operating point to where the plant, not the model, meets the references.
PlantModel identify(const scenario::Scenario& s, const analysis::LoopReport& r, std::size_t days, std::uint64_t seed) {
  const std::size_t m = s.suburbs.size();
  const Eigen::MatrixXd model_j = r.point.jacobian();
  const std::vector<double> floor = r.point.binomial_floor();
  std::vector<double> amplitude(m);
  for (std::size_t j = 0; j < m; ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const double move = std::max(3.0 * floor[j], 0.1 * s.suburbs[j].control.reference);
    amplitude[j] = model_j(jj, jj) > 0.0 ? move / model_j(jj, jj) : 1.0;
  }
  const loop::SignalLayout layout = s.signal_layout(s.plant_metrics());
  auto plant = sumo::make_sumo_plant(sumo::PlantRequest{*s.sumo, s.suburb_names(), s.city, s.classes, std::nullopt, {}, {}});
  random::Rng rng = random::make_rng(seed, 0);
  plant->start_run(0, rng);
  std::vector<double> row(layout.size());
  const auto run_day = [&](std::size_t k, const std::vector<double>& incentive) {
    std::fill(row.begin(), row.end(), 0.0);
    const std::span<double> all(row);
    plant->step(k, incentive, rng, loop::PlantOutput{layout.occupancy(all), layout.choices(all), layout.metrics(all)});
    return std::vector<double>(layout.occupancy(all).begin(), layout.occupancy(all).begin() + static_cast<long>(m));
  };
  run_day(0, r.point.incentive);
  PlantModel model;
  Eigen::MatrixXd X(static_cast<Eigen::Index>(days), static_cast<Eigen::Index>(m + 1));
  Eigen::MatrixXd Y(static_cast<Eigen::Index>(days), static_cast<Eigen::Index>(m));
  for (std::size_t k = 0; k < days; ++k) {
    std::vector<double> incentive = r.point.incentive;
    const auto kk = static_cast<Eigen::Index>(k);
    X(kk, 0) = 1.0;
    for (std::size_t j = 0; j < m; ++j) {
      const double sign = std::popcount(k & (j + 1)) % 2 == 0 ? 1.0 : -1.0;
      incentive[j] += sign * amplitude[j];
      X(kk, static_cast<Eigen::Index>(j + 1)) = sign * amplitude[j];
    }
    const std::vector<double> y = run_day(k + 1, incentive);
    for (std::size_t j = 0; j < m; ++j) Y(kk, static_cast<Eigen::Index>(j)) = y[j];
    model.probes.push_back(fmt::format("probe day {}/{}: incentives {:.4g} -> occupancy {}", k + 1, days,
                                       fmt::join(incentive, ", "), fmt::join(y, ", ")));
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < static_cast<Eigen::Index>(m + 1))
    bad_argument("--identify", fmt::format("{} probing days do not separate {} suburbs; use {}", days, m, std::bit_ceil(m + 1)));
  const Eigen::MatrixXd beta = qr.solve(Y);  // (M + 1) x M
  model.jacobian = beta.bottomRows(static_cast<Eigen::Index>(m)).transpose();
  model.covariance = r.point.covariance();  // the logit's floor; the fit's residuals are too few days to beat it
  Eigen::VectorXd gap(static_cast<Eigen::Index>(m));
  for (std::size_t j = 0; j < m; ++j)
    gap(static_cast<Eigen::Index>(j)) = s.suburbs[j].control.reference - beta(0, static_cast<Eigen::Index>(j));
  const Eigen::VectorXd step = model.jacobian.fullPivLu().solve(gap);
  const auto limits = s.incentive_limits();
  model.operating_incentive = r.point.incentive;
  for (std::size_t j = 0; j < m; ++j) {
    double& pi = model.operating_incentive[j];
    pi += step(static_cast<Eigen::Index>(j));
    if (limits[j]) pi = std::clamp(pi, limits[j]->min, limits[j]->max);
  }
  const Eigen::MatrixXd residual = Y - X * beta;
  model.source = fmt::format("the plant, identified from {} probing days in SUMO (residual std {:.3g} vehicles)", days,
                             std::sqrt(residual.squaredNorm() / static_cast<double>(residual.size())));
  return model;
}

std::string controller_yaml(const design::SuburbDesign& d, design::ControllerForm form) {
  if (d.kappa == 0.0) return fmt::format("{{type: lag, alpha: 0, beta: 0, kappa: 0, feedforward: {:.6g}}}", d.feedforward);
  if (form == design::ControllerForm::pi)
    return fmt::format("{{type: pi, kp: 0, ki: {:.6g}, feedforward: {:.6g}}}", d.kappa, d.feedforward);
  return fmt::format("{{type: lag, alpha: 0, beta: {:.6g}, kappa: {:.6g}, feedforward: {:.6g}}}", d.beta, d.kappa,
                     d.feedforward);
}

std::string design_comment(const scenario::Scenario& s, const analysis::LoopReport& logit, const PlantModel& model,
                           const design::Design& d, const design::TuneGoals& goals, double model_error_utility) {
  std::string c;
  c += fmt::format("# Controllers designed by `ergopark tune` from {},\n"
                   "# for a stationary error spread of at most {:.3g}x the binomial floor{}{}.\n"
                   "# Each is {}: feedforward pi* (the incentive at\n"
                   "# which the plant meets the reference) plus feedback with the same loop gain g = kappa J_jj = {:.3g}.\n",
                   model.source, goals.spread,
                   goals.settle_steps ? fmt::format(", settling within {} steps", *goals.settle_steps) : "",
                   d.form == design::ControllerForm::lag
                       ? fmt::format(" and at most {:.3g} % of a model error left in any direction", 100.0 * goals.steady_error)
                       : "",
                   d.form == design::ControllerForm::lag
                       ? fmt::format("pi[k] = pi* + {:.6g} (pi[k-1] - pi*) + kappa e[k]", d.suburbs.front().beta)
                       : "pi[k] = pi* + (pi[k-1] - pi*) + ki e[k]",
                   d.loop_gain);
  for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const double model_j = logit.point.jacobian()(jj, jj);
    c += fmt::format("#   {}: pi* = {:.4g} {}, J = {:.4g} vehicles per {}{}, kappa = {:.4g}; predicted error std {:.3g} "
                     "(floor {:.3g}, {:.2f}x)\n",
                     s.suburbs[j].name, d.suburbs[j].feedforward, s.money_unit(), model.jacobian(jj, jj),
                     s.currency.empty() ? "unit" : s.currency,
                     model.probes.empty() ? "" : fmt::format(" (logit: {:.4g})", model_j), d.suburbs[j].kappa,
                     d.analysis.error_std[j], d.analysis.floor[j], d.analysis.error_std[j] / d.analysis.floor[j]);
  }
  c += fmt::format("# Linearised closed loop: {}.\n", analysis::loop_verdict(d.analysis, {}));
  const auto effects = analysis::model_error_effects(s, model.operating_incentive, d.analysis, model_error_utility);
  for (const auto& line : analysis::format_model_errors(d.analysis, effects, model_error_utility, s.suburb_names()))
    c += fmt::format("# {}\n", line);
  for (const auto& note : d.notes) c += fmt::format("# Note: {}.\n", note);
  return c;
}

}  // namespace

int command_tune(const TuneArgs& args) {
  if (args.type != "lag" && args.type != "pi") bad_argument("--type", fmt::format("expected lag or pi, found '{}'", args.type));
  if (!(args.goals.spread > 1.0))
    bad_argument("--spread", fmt::format("expected a spread above 1 (times the binomial floor, the spread of the best "
                                         "constant incentive), found {}",
                                         args.goals.spread));
  if (args.goals.settle_steps && *args.goals.settle_steps == 0) bad_argument("--settle", "expected at least 1 step, found 0");
  if (args.out.empty()) bad_argument("--out", "expected the file to write the tuned scenario to");
  const scenario::Scenario s = scenario::load_scenario(args.scenario);
  // The tuned scenario may replace the one read (tuning in place), never a file of its network.
  const std::vector<fs::path> inputs = input_files(s, s.path);
  check_output_file(args.out, {inputs.begin() + 1, inputs.end()}, "--out");
  if (args.identify_days && !s.sumo)
    bad_argument("--identify", "expected a SUMO scenario (an abstract scenario's plant is its logit model)");
  if (!(args.steady_error_percent > 0.0 && args.steady_error_percent < 100.0))
    bad_argument("--steady-error", fmt::format("expected a percentage above 0 and below 100 (the part of a model error "
                                               "the loop may leave; 100 is no feedback), found {}",
                                               args.steady_error_percent));
  if (!(std::isfinite(args.model_error_utility) && args.model_error_utility != 0.0))
    bad_argument("--model-error", fmt::format("expected a finite utility other than 0, found {}", args.model_error_utility));
  design::TuneGoals goals = args.goals;
  goals.form = args.type == "pi" ? design::ControllerForm::pi : design::ControllerForm::lag;
  goals.steady_error = args.steady_error_percent / 100.0;

  const analysis::LoopReport before = analysis::analyse_loop(s);
  // A reference the logit cannot meet (0 or every driver; beyond the limits' reach) leaves nothing to
  // design: the feedforward would sit at a limit and the feedback wind against it.
  if (!before.point.unreachable.empty()) {
    const YAML::Node suburbs = YAML::Load(s.source)["suburbs"];
    std::vector<Problem> problems;
    for (std::size_t j : before.point.unreachable) {
      const YAML::Mark mark = suburbs[j]["reference"].Mark();
      problems.push_back(Problem{s.path.string(), mark.line + 1, mark.column + 1, fmt::format("suburbs[{}].reference", j),
                                 fmt::format("expected a reference an incentive within the limits reaches (the logit gives "
                                             "every location a share: above 0, below the {} drivers), found {} (at the "
                                             "nearest limit, an incentive of {:.4g}, E[occupancy] is {:.4g}): nothing to tune",
                                             s.num_drivers(), s.suburbs[j].control.reference, before.point.incentive[j],
                                             before.point.response.expected(static_cast<Eigen::Index>(j)))});
    }
    throw InputError(std::move(problems));
  }
  if (args.identify_days) {
    // The fit has a slope per suburb and an intercept; what is left over is all that tells its noise.
    const std::size_t m = s.suburbs.size(), days = *args.identify_days;
    if (days < m + 2)
      bad_argument("--identify", fmt::format("expected at least {} probing days for {} (a slope each, an "
                                             "intercept and one day to spare), found {}",
                                             m + 2, counted(m, "suburb", "suburbs"), days));
    if (days < m + 4)
      spdlog::warn("--identify {}: the fit of {} keeps only {} spare; {} days or more give it the 3 a "
                   "least-squares fit needs to be trusted",
                   days, counted(m, "suburb", "suburbs"), counted(days - m - 1, "day", "days"), m + 4);
    spdlog::info("identifying the plant in SUMO: day 0 (random initial choices), then {} probing days", days);
  }
  const PlantModel model =
      args.identify_days ? identify(s, before, *args.identify_days, args.seed.value_or(s.ensemble.seed)) : logit_model(before);
  for (const auto& line : model.probes) spdlog::info("{}", line);
  std::vector<loop::SuburbControl> current;
  for (const auto& sub : s.suburbs) current.push_back(sub.control);
  design::Design d = design::tune(current, model.jacobian, model.covariance, model.operating_incentive, goals);
  // The design's predictions are those of a linear loop with Gaussian noise: with a spread below one
  // vehicle the occupancy is a count of a few drivers, and spread and settling are not what it will show.
  for (std::size_t j = 0; j < s.suburbs.size(); ++j)
    if (const double floor = std::sqrt(std::max(0.0, model.covariance(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j))));
        floor < 1.0) {
      d.notes.push_back(fmt::format("{}: its binomial floor is {:.3g} vehicles, so its occupancy takes only a few values; "
                                    "the predicted spread and settling assume many drivers and will not hold (run an "
                                    "ensemble of the tuned scenario to see what it does)",
                                    s.suburbs[j].name, floor));
      spdlog::warn("{}", d.notes.back());
    }

  std::vector<std::string> controllers;
  for (const auto& sd : d.suburbs) controllers.push_back(controller_yaml(sd, d.form));
  const std::string comment = design_comment(s, before, model, d, goals, args.model_error_utility);
  // Only the controllers change, and each filter starts at the reference so that the loop starts at
  // rest at its operating point (see design/tuner.hpp).
  std::string text = scenario::with_suburb_values(s.source, s.path.string(), "controller",
                                                  [&](std::size_t j, const YAML::Node&) { return controllers[j]; });
  text = scenario::with_suburb_values(text, s.path.string(), "filter", [](std::size_t, const YAML::Node& filter) {
    YAML::Node started = YAML::Clone(filter);
    started["initial"] = "reference";
    return scenario::flow_yaml(started);
  });
  text = scenario::with_comment_block(text, s.path.string(), scenario::kDesignBlock, comment);
  const fs::path out(args.out);
  text = scenario::with_network_from(text, s, out);
  scenario::parse_scenario(text, out.string());  // the file written must load: a failure here is ours, not the user's
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  io::write_atomically(out, text);
  fmt::print("{}", comment);
  if (goals.form == design::ControllerForm::pi)
    spdlog::warn("a PI controller has its pole at 1: Theorem 1's precondition does not hold (use --type lag to keep it)");
  spdlog::info("tuned scenario written to {}", out.string());
  return 0;
}

}  // namespace ergopark::app
