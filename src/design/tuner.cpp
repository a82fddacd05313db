#include "design/tuner.hpp"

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

struct Candidate {
  double gain;
  Design design;
};

Design design_for(std::span<const loop::SuburbControl> current, const Eigen::MatrixXd& jacobian,
                  const Eigen::MatrixXd& covariance, std::span<const double> feedforward, ControllerForm form,
                  double gain) {
  Design d;
  d.loop_gain = gain;
  d.form = form;
  for (std::size_t j = 0; j < current.size(); ++j) {
    const double sensitivity = jacobian(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j));
    SuburbDesign s;
    s.kappa = sensitivity > kNoSensitivity ? gain / sensitivity : 0.0;
    s.beta = form == ControllerForm::lag ? kTunedBeta : 1.0;
    s.feedforward = feedforward[j];
    d.suburbs.push_back(s);
    d.controls.push_back(loop::SuburbControl{current[j].reference, make_controller(s, form, current[j].controller.limits()),
                                             current[j].filter, loop::FilterStart::reference});
  }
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

  // Loop gains from 0.005 to 1.99, geometrically spaced (finer where the spread is near the floor).
  std::vector<Candidate> admissible;
  std::optional<Candidate> least_spread;
  constexpr int kGains = 160;
  for (int i = 0; i < kGains; ++i) {
    const double g = 0.005 * std::pow(1.99 / 0.005, static_cast<double>(i) / (kGains - 1));
    Design d = design_for(current, jacobian, covariance, feedforward, goals.form, g);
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
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(jacobian(j, j) > kNoSensitivity))
      notes.push_back(fmt::format("suburb {}: an incentive moves no one here (sensitivity {:.3g}); it keeps the "
                                  "feedforward incentive only",
                                  j, jacobian(j, j)));
  d.notes = std::move(notes);
  return d;
}

}  // namespace ergopark::design
