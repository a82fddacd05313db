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

namespace ergopark::app {

struct LoopReport {
  design::OperatingPoint point;
  design::LoopAnalysis loop;
  std::vector<double> swing;  // mean-field half peak-to-peak per suburb, when the linearisation is unstable
  bool theorem_precondition = false;  // every controller and filter stable
};

LoopReport analyse_loop(const scenario::Scenario& s);

// The report as `check` prints it and as `check --json` writes it.
std::string format_report(const scenario::Scenario& s, const LoopReport& r);
nlohmann::json report_json(const scenario::Scenario& s, const LoopReport& r);

// "0.9, 0.5+0.1i" with `digits` significant digits; "none (static gain)" for no poles.
std::string format_poles(const Eigen::VectorXcd& poles, int digits);

// One line: "stable, predicted spread 1.2x the floor, settling ~4 steps" or "UNSTABLE (...)".
std::string loop_verdict(const design::LoopAnalysis& a, const std::vector<double>& swing);

}  // namespace ergopark::app
