#include "design/tuner.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ergopark::design {
namespace {

// Below this sensitivity (vehicles per unit of incentive) an incentive moves no one: the suburb
// cannot be steered, and its controller is left at its feedforward.
constexpr double kNoSensitivity = 1e-9;
// The least leak a lag design gets (beta = 1 - 1e-6): closer to 1 it is an integrator in all but name.
constexpr double kSmallestLeak = 1e-6;

struct Candidate {
  double gain;
  Design design;
};

std::vector<loop::SuburbControl> controls_for(std::span<const loop::SuburbControl> current,
                                              std::span<const SuburbDesign> suburbs, ControllerForm form) {
  std::vector<loop::SuburbControl> out;
  for (std::size_t j = 0; j < current.size(); ++j)
    out.push_back(loop::SuburbControl{current[j].reference, make_controller(suburbs[j], form, current[j].controller.limits()),
                                      current[j].filter, loop::FilterStart::reference});
  return out;
}

// The largest singular value of the steady error among the suburbs an incentive can steer (the others
// keep their whole error whatever the design).
double steered_bound(const Eigen::MatrixXd& steady, std::span<const SuburbDesign> suburbs) {
  std::vector<Eigen::Index> steered;
  for (std::size_t j = 0; j < suburbs.size(); ++j)
    if (suburbs[j].kappa != 0.0) steered.push_back(static_cast<Eigen::Index>(j));
  if (steered.empty()) return 0.0;
  const Eigen::MatrixXd block = steady(steered, steered);
  return Eigen::JacobiSVD<Eigen::MatrixXd>(block).singularValues()(0);
}

// The leak 1 - beta for a lag design of these gains: the largest (the quickest to forget, the furthest
// from an integrator) whose steady error is within `goal` in every direction. The steady error falls as
// the leak does (the controllers' DC gain kappa / (1 - beta) grows), so bisection on log(leak) finds it.
double leak_for(std::span<const loop::SuburbControl> current, std::vector<SuburbDesign> suburbs,
                const Eigen::MatrixXd& jacobian, double goal) {
  const auto bound = [&](double leak) {
    for (auto& s : suburbs) s.beta = 1.0 - leak;
    return steered_bound(steady_error(controls_for(current, suburbs, ControllerForm::lag), jacobian), suburbs);
  };
  double lo = std::log(kSmallestLeak), hi = std::log(0.5);
  if (bound(std::exp(hi)) <= goal) return std::exp(hi);
  if (bound(std::exp(lo)) > goal) return kSmallestLeak;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (bound(std::exp(mid)) <= goal ? lo : hi) = mid;
  }
  return std::exp(lo);
}

Design design_for(std::span<const loop::SuburbControl> current, const Eigen::MatrixXd& jacobian,
                  const Eigen::MatrixXd& covariance, std::span<const double> feedforward, const TuneGoals& goals,
                  double gain) {
  Design d;
  d.loop_gain = gain;
  d.form = goals.form;
  for (std::size_t j = 0; j < current.size(); ++j) {
    const double sensitivity = jacobian(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j));
    SuburbDesign s;
    s.kappa = sensitivity > kNoSensitivity ? gain / sensitivity : 0.0;
    s.feedforward = feedforward[j];
    d.suburbs.push_back(s);
  }
  if (goals.form == ControllerForm::lag) {
    const double beta = 1.0 - leak_for(current, d.suburbs, jacobian, goals.steady_error);
    for (auto& s : d.suburbs) s.beta = beta;
  }
  d.controls = controls_for(current, d.suburbs, goals.form);
  d.analysis = analyse(d.controls, jacobian, covariance);
  return d;
}

}  // namespace

control::Controller make_controller(const SuburbDesign& d, ControllerForm form,
                                    const std::optional<control::Limits>& limits) {
  if (d.kappa == 0.0) return control::Controller::constant(d.feedforward);
  const control::StateSpace system =
      form == ControllerForm::lag ? control::lag_controller(0.0, d.beta, d.kappa) : control::pi_controller(0.0, d.kappa);
  return control::Controller(system, limits, d.feedforward);
}

Design tune(std::span<const loop::SuburbControl> current, const Eigen::MatrixXd& jacobian,
            const Eigen::MatrixXd& covariance, std::span<const double> feedforward, const TuneGoals& goals) {
  const auto m = static_cast<Eigen::Index>(current.size());
  if (jacobian.rows() != m || jacobian.cols() != m || covariance.rows() != m || covariance.cols() != m ||
      feedforward.size() != current.size())
    throw std::invalid_argument("tune: the Jacobian, covariance and feedforward must have one row per suburb");
  if (!(goals.spread > 1.0))
    throw std::invalid_argument(fmt::format("tune: a spread goal must exceed 1 (the binomial floor is the spread at "
                                            "the best constant incentive), found {}", goals.spread));
  if (!(goals.steady_error > 0.0 && goals.steady_error < 1.0))
    throw std::invalid_argument(fmt::format("tune: a steady-error goal must lie in (0, 1) (the part of a model error "
                                            "left; 1 is no feedback), found {}", goals.steady_error));

  // Loop gains from 0.005 to 1.99, geometrically spaced (finer where the spread is near the floor).
  std::vector<Candidate> admissible;
  std::optional<Candidate> least_spread;
  constexpr int kGains = 160;
  for (int i = 0; i < kGains; ++i) {
    const double g = 0.005 * std::pow(1.99 / 0.005, static_cast<double>(i) / (kGains - 1));
    Design d = design_for(current, jacobian, covariance, feedforward, goals, g);
    if (!d.analysis.stable) continue;
    if (!least_spread || d.analysis.spread_ratio() < least_spread->design.analysis.spread_ratio())
      least_spread = Candidate{g, d};
    if (d.analysis.spread_ratio() <= goals.spread) admissible.push_back(Candidate{g, std::move(d)});
  }
  const auto settle = [](const Candidate& c) { return *c.design.analysis.settling_steps; };
  const auto spread = [](const Candidate& c) { return c.design.analysis.spread_ratio(); };
  std::optional<Candidate> chosen;
  std::vector<std::string> notes;
  if (admissible.empty()) {
    if (!least_spread) throw std::invalid_argument("tune: no loop gain gives a stable linearised loop");
    chosen = least_spread;
    notes.push_back(fmt::format("no design reaches a spread of {:.3g}x the floor with these filters; the least is "
                                "{:.3g}x",
                                goals.spread, spread(*chosen)));
  } else {
    for (const Candidate& c : admissible) {
      bool better = false;
      if (!chosen) better = true;
      else if (goals.settle_steps) {
        const bool meets = settle(c) <= *goals.settle_steps, chosen_meets = settle(*chosen) <= *goals.settle_steps;
        better = meets != chosen_meets ? meets
                 : meets               ? spread(c) < spread(*chosen)
                                       : settle(c) < settle(*chosen);
      } else {
        better = settle(c) < settle(*chosen) || (settle(c) == settle(*chosen) && spread(c) < spread(*chosen));
      }
      if (better) chosen = c;
    }
    if (goals.settle_steps && settle(*chosen) > *goals.settle_steps)
      notes.push_back(fmt::format("settling in {} steps needs more spread than {:.3g}x the floor; the fastest design "
                                  "within it settles in {}",
                                  *goals.settle_steps, goals.spread, settle(*chosen)));
  }
  Design d = std::move(chosen->design);
  if (d.form == ControllerForm::lag && d.analysis.stable) {
    const double left = steered_bound(d.analysis.steady_error, d.suburbs);
    if (left > goals.steady_error * (1.0 + 1e-6))
      notes.push_back(fmt::format("no lag design leaves less than {:.3g} % of a model error in every direction (goal "
                                  "{:.3g} %): some direction of the occupancies no incentive moves",
                                  100.0 * left, 100.0 * goals.steady_error));
  }
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(jacobian(j, j) > kNoSensitivity))
      notes.push_back(fmt::format("suburb {}: an incentive moves no one here (sensitivity {:.3g}); it keeps the "
                                  "feedforward incentive only",
                                  j, jacobian(j, j)));
  d.notes = std::move(notes);
  return d;
}

}  // namespace ergopark::design
