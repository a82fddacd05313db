#pragma once
// A scenario's closed loop on its own drivers' logit model: the operating point pi*, the linearised
// loop's poles and predicted spread, and (when that loop is unstable) the mean-field swings it herds
// into. What `check` prints and `tune` designs from.
#include "choice/population.hpp"
#include "design/closed_loop.hpp"
#include "design/operating_point.hpp"
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace ergopark::analysis {

// What a model wrong by `utility` utils does to the loop (in vehicles, occupancy minus reference, per
// suburb): a location's utility off for every class moves the expected occupancies at pi* by d (on the
// logit, not linearised); feedforward alone then leaves d, and the stable loop settles at
// -steady_error d (design::LoopAnalysis). Two kinds: the City liked more (drivers leave every suburb:
// the common mode, which a loop tuned suburb by suburb rejected worst), and each suburb liked less.
struct ModelErrorEffect {
  std::string what;
  std::vector<double> open_loop;    // feedforward alone
  std::vector<double> closed_loop;  // this loop, in steady state (empty when it is unstable)
};

struct LoopReport {
  design::OperatingPoint point;
  design::LoopAnalysis loop;
  std::vector<double> swing;  // mean-field half peak-to-peak per suburb, when the linearisation is unstable
  bool theorem_precondition = false;  // every controller and filter stable
  std::vector<std::string> integrators;  // suburbs whose controller has a pole at 1 (outside Theorem 1)
  double model_error_utility = 0.0;
  std::vector<ModelErrorEffect> model_errors;
  // Each class's expected shares of its drivers at pi*, per location (suburbs, then the City), and the
  // classes that are all-or-nothing there: at least kAllOrNothing of the class at one location, or at
  // most 1 - kAllOrNothing of it in the City (incentives then move all of it or none).
  std::vector<std::vector<double>> class_shares;
  std::vector<std::string> all_or_nothing;
};
inline constexpr double kAllOrNothing = 0.99;

// The model errors reported are of `model_error_utility` utils (tune --model-error; 1 by default).
inline constexpr double kModelErrorUtility = 1.0;
LoopReport analyse_loop(const scenario::Scenario& s, double model_error_utility = kModelErrorUtility);

// The effects of errors of `utility` utils on a loop linearised at `incentive` (pi*).
std::vector<ModelErrorEffect> model_error_effects(const scenario::Scenario& s, std::span<const double> incentive,
                                                  const design::LoopAnalysis& loop, double utility);

// The report's lines on them ("Model error ..."), for check and for tune's comment block; with more than
// 8 suburbs each line gives the largest effect and its suburb (of `suburbs`, in signal order).
std::vector<std::string> format_model_errors(const design::LoopAnalysis& loop, const std::vector<ModelErrorEffect>& effects,
                                             double utility, const std::vector<std::string>& suburbs);

// The report as `check` prints it and as `check --json` writes it.
std::string format_report(const scenario::Scenario& s, const LoopReport& r);
nlohmann::json report_json(const scenario::Scenario& s, const LoopReport& r);

// "0.9, 0.5+0.1i" with `digits` significant digits; "none (static gain)" for no poles.
std::string format_poles(const Eigen::VectorXcd& poles, int digits);

// One line: "stable, predicted spread 1.2x the floor, settling ~4 steps" or "UNSTABLE (...)".
std::string loop_verdict(const design::LoopAnalysis& a, const std::vector<double>& swing);

}  // namespace ergopark::analysis
