// The regression gate (analysis/gate.hpp): reading runs.csv, the verdicts and exit codes on hand-made tables,
// and its error rates measured on the abstract plant, where the truth is cheap: false alarms between
// results that differ only by their seeds, and detection of a real change of twice the tolerance.
#include "analysis/gate.hpp"

#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "loop/ensemble.hpp"
#include "loop/run_window.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "support/scenario_text.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace analysis = ergopark::analysis;
namespace app = ergopark::app;
namespace fs = std::filesystem;
namespace loop = ergopark::loop;
namespace scenario = ergopark::scenario;
namespace stats = ergopark::stats;
using analysis::GateReport;
using analysis::GateSettings;
using analysis::MetricVerdict;
using analysis::RunTable;

// The one problem of a refused runs.csv, as main prints it.
std::string refusal(const std::string& text) {
  try {
    analysis::parse_run_table(text, "runs.csv");
  } catch (const scenario::InputError& e) {
    EXPECT_EQ(e.problems().size(), 1U);
    return e.problems().at(0).to_string();
  }
  return "(accepted)";
}

constexpr const char* kHeader = "policy,run,signal,value\n";

TEST(GateReading, RefusesMalformedRunsCsvNamingTheLine) {
  EXPECT_EQ(refusal(""), "runs.csv:1:1: expected the header policy,run,signal,value, found an empty file");
  EXPECT_EQ(refusal("policy,run,value\nnone,0,1\n"),
            "runs.csv:1:1: expected the header policy,run,signal,value, found 'policy,run,value'");
  EXPECT_EQ(refusal(kHeader), "runs.csv: expected one line per policy, run and signal after the header, found no runs");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,1\nnone,1,occupancy.s\n"),
            "runs.csv:3:1: expected 4 fields policy,run,signal,value, found 3 in 'none,1,occupancy.s'");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,1,2\n"),
            "runs.csv:2:1: expected 4 fields policy,run,signal,value, found 5 in 'none,0,occupancy.s,1,2'");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,-1,occupancy.s,1\n"),
            "runs.csv:2:6: expected a run index (a whole number), found '-1'");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,1\nnone,1,occupancy.s,1.5x\n"),
            "runs.csv:3:20: expected a number, found '1.5x'");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,\n"), "runs.csv:2:20: expected a number, found ''");
  EXPECT_EQ(refusal(std::string(kHeader) + ",0,occupancy.s,1\n"),
            "runs.csv:2:1: expected a policy name, found nothing");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,1\n\nnone,1,occupancy.s,2\n"),
            "runs.csv:3:1: expected policy,run,signal,value, found an empty line");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,occupancy.s,1\nnone,1,occupancy.s,2\nnone,0,occupancy.s,3\n"),
            "runs.csv:4:1: expected one value per policy, run and signal, found occupancy.s of run 0 of policy none "
            "again (first at line 2)");
  EXPECT_EQ(refusal(std::string(kHeader) + "none,0,a,1\nnone,0,b,1\nnone,1,a,2\n"),
            "runs.csv: expected every run of policy none to have every signal, found run 1 without b");
}

TEST(GateReading, ReadsEveryValueExactly) {
  // CRLF line ends, no final newline, values in runs.csv's shortest round-trip form, nan for a diverged run.
  const RunTable t = analysis::parse_run_table(
      "policy,run,signal,value\r\nnone,3,occupancy.s,0.1\r\nnone,4,occupancy.s,1e-300\r\nfixed,0,occupancy.s,"
      "-2.5\r\nnone,3,swing.s,nan\r\nnone,4,swing.s,17\r\nfixed,1,occupancy.s,1.7976931348623157e308",
      "runs.csv");
  ASSERT_EQ(t.policies.size(), 2U);
  EXPECT_EQ(t.policies[0].name, "none");
  EXPECT_EQ(t.policies[0].runs, (std::vector<std::uint64_t>{3, 4}));
  EXPECT_EQ(t.policies[0].signals, (std::vector<std::string>{"occupancy.s", "swing.s"}));
  EXPECT_EQ(*t.policies[0].find("occupancy.s"), (std::vector<double>{0.1, 1e-300}));
  EXPECT_TRUE(std::isnan(t.policies[0].find("swing.s")->at(0)));
  EXPECT_EQ(*t.find("fixed")->find("occupancy.s"), (std::vector<double>{-2.5, 1.7976931348623157e308}));
  EXPECT_FALSE(t.seed);
}

// A results directory as ensemble writes one: runs.csv and summary.json (seed, policy, runs).
fs::path write_result(const std::string& name, const std::string& runs_csv, const std::string& summary) {
  const fs::path dir = fs::temp_directory_path() / ("ergopark_gate_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "runs.csv") << runs_csv;
  if (!summary.empty()) std::ofstream(dir / "summary.json") << summary;
  return dir;
}

const std::string kTwoRuns = std::string(kHeader) + "controlled,0,occupancy.s,1\ncontrolled,1,occupancy.s,2\n";

TEST(GateReading, TakesTheSeedFromSummaries) {
  const fs::path ensemble = write_result("ensemble", kTwoRuns, R"({"seed": 7, "policy": "controlled", "runs": 2})");
  EXPECT_EQ(analysis::read_run_table(ensemble).seed, std::optional<std::uint64_t>(7));
  EXPECT_EQ(analysis::read_run_table(ensemble / "runs.csv").seed, std::optional<std::uint64_t>(7));
  // A compare directory: one summary per policy, all with the same seed.
  const fs::path compare = write_result("compare", kTwoRuns, "");
  fs::create_directories(compare / "controlled");
  std::ofstream(compare / "controlled" / "summary.json") << R"({"seed": 3, "runs": 2})";
  EXPECT_EQ(analysis::read_run_table(compare).seed, std::optional<std::uint64_t>(3));
  // No summary: the seed is unknown (and the gate unpaired).
  EXPECT_FALSE(analysis::read_run_table(write_result("bare", kTwoRuns, "")).seed);
  // A summary of another result than runs.csv's.
  try {
    analysis::read_run_table(write_result("stale", kTwoRuns, R"({"seed": 7, "policy": "controlled", "runs": 5})"));
    ADD_FAILURE() << "a stale runs.csv was read";
  } catch (const scenario::InputError& e) {
    EXPECT_NE(e.problems().at(0).to_string().find("summary.json: runs: expected 2 runs, as runs.csv has of policy "
                                                  "controlled, found 5"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(analysis::read_run_table(write_result("empty", "", "") / "nothing"), scenario::InputError);
  fs::remove_all(ensemble.parent_path());
}

// A table of one policy from per-signal values of runs 0, 1, ...
RunTable table(std::vector<std::pair<std::string, std::vector<double>>> signals, std::optional<std::uint64_t> seed = 1,
               std::string policy = "controlled") {
  RunTable t;
  t.source = "t";
  t.seed = seed;
  analysis::PolicyRuns p;
  p.name = std::move(policy);
  for (std::size_t r = 0; r < signals.at(0).second.size(); ++r) p.runs.push_back(r);
  for (auto& [name, values] : signals) {
    p.signals.push_back(name);
    p.values.push_back(values);
  }
  t.policies.push_back(std::move(p));
  return t;
}

const analysis::MetricResult* metric(const GateReport& r, const std::string& name) {
  for (const auto& m : r.metrics)
    if (m.metric == name) return &m;
  return nullptr;
}

TEST(Gate, ATableAgainstItselfIsEquivalent) {
  const RunTable t = table({{"occupancy.s", {24, 26, 25.5, 23}},
                            {"incentive.s", {0, 0, 0, 0}},  // all alike: equivalent with a zero tolerance
                            {"error.s", {1, -1, -0.5, 2}},
                            {"choices.c.s", {24, 26, 25, 23}},
                            {"square_error.s", {1, 1, 0.25, 4}}});
  const GateReport r = analysis::gate(t, t, GateSettings{});
  EXPECT_EQ(r.exit_code, 0) << analysis::format_gate_report(r);
  EXPECT_EQ(r.verdict, "equivalent");
  // choices.* and error.* are left out, square_error.s is tested as its root.
  ASSERT_EQ(r.metrics.size(), 3U);
  EXPECT_EQ(r.metrics[0].metric, "occupancy.s");
  EXPECT_EQ(r.metrics[1].metric, "incentive.s");
  EXPECT_EQ(r.metrics[2].metric, "rms_error.s");
  EXPECT_DOUBLE_EQ(r.metrics[2].base_mean, (1 + 1 + 0.5 + 2) / 4.0);
  for (const auto& m : r.metrics) {
    EXPECT_TRUE(m.paired);
    EXPECT_TRUE(m.identical);
    EXPECT_EQ(m.verdict, MetricVerdict::equivalent);
  }
  const std::string text = analysis::format_gate_report(r);
  EXPECT_EQ(text.substr(text.rfind("verdict:")),
            "verdict: equivalent: all 3 metrics within their tolerances (TOST, Holm-corrected, 95% confidence)\n");
  const auto j = nlohmann::json::parse(analysis::gate_report_json(r));
  EXPECT_EQ(j["exit_code"], 0);
  EXPECT_EQ(j["metrics"][0]["tolerance_rule"], "5% of |base mean|");
}

TEST(Gate, ResultsOfOtherSignalsPoliciesOrTooFewRunsCannotBeCompared) {
  const RunTable a = table({{"occupancy.s", {1, 2, 3}}, {"swing.s", {1, 2, 3}}});
  const RunTable b = table({{"occupancy.t", {1, 2, 3}}, {"swing.t", {1, 2, 3}}});
  GateReport r = analysis::gate(a, b, GateSettings{});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.verdict, "incomparable");
  ASSERT_EQ(r.problems.size(), 1U);
  EXPECT_EQ(r.problems[0], "policy controlled has other signals (another scenario?): in BASE only occupancy.s, "
                           "swing.s; in NEW only occupancy.t, swing.t");
  EXPECT_TRUE(r.metrics.empty());

  r = analysis::gate(a, table({{"occupancy.s", {1, 2, 3}}, {"swing.s", {1, 2, 3}}}, 1, "band"), GateSettings{});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.problems, (std::vector<std::string>{"policy controlled is in BASE only", "policy band is in NEW only"}));

  r = analysis::gate(a, table({{"occupancy.s", {1}}, {"swing.s", {1}}}), GateSettings{});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.problems, (std::vector<std::string>{"policy controlled has 1 run in NEW: an interval needs at least 2"}));

  GateSettings only;
  only.metrics = {"controlled/occupancy.s", "metric.cbd_vehicle_km"};
  r = analysis::gate(a, a, only);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.problems, (std::vector<std::string>{"--metrics metric.cbd_vehicle_km: no policy of BASE or NEW "
                                                  "has a metric metric.cbd_vehicle_km"}));
  only.metrics = {"swing.s"};
  r = analysis::gate(a, table({{"occupancy.s", {1, 2, 3}}}), only);
  EXPECT_EQ(r.problems,
            (std::vector<std::string>{"--metrics swing.s: metric swing.s of policy controlled is missing in NEW"}));
  // A tolerance for a metric not tested is a typo, not a no-op.
  GateSettings typo;
  analysis::set_tolerances(typo, {"ocupancy.s=1"});
  r = analysis::gate(a, a, typo);
  EXPECT_EQ(r.problems, (std::vector<std::string>{"--tolerance ocupancy.s: no metric tested is called so"}));
  // A diverged run.
  r = analysis::gate(a, table({{"occupancy.s", {1, NAN, 3}}, {"swing.s", {1, 2, 3}}}), GateSettings{});
  EXPECT_EQ(r.problems, (std::vector<std::string>{"controlled/occupancy.s: run 1 of NEW is not a finite number "
                                                  "(nan): a diverged run?"}));
}

TEST(Gate, ToleranceRules) {
  GateSettings s;
  analysis::set_tolerances(s, {"10%", "swing.s=0.5", "controlled/swing.s=0.25", "occupancy.s=1%"});
  EXPECT_DOUBLE_EQ(s.tolerance.value, 0.1);
  EXPECT_FALSE(s.tolerances.at("swing.s").relative);
  EXPECT_TRUE(s.tolerances.at("occupancy.s").relative);
  // incentive.s about zero: its tolerance scales with the base std instead of |mean| (~0).
  const RunTable base = table({{"occupancy.s", {20, 30}}, {"swing.s", {1, 2}}, {"incentive.s", {-1, 1.2}}});
  const RunTable next = table({{"occupancy.s", {21, 29}}, {"swing.s", {1, 2}}, {"incentive.s", {-1, 1}}}, 2);
  const GateReport r = analysis::gate(base, next, s);
  ASSERT_NE(r.exit_code, 2) << analysis::format_gate_report(r);
  EXPECT_DOUBLE_EQ(metric(r, "occupancy.s")->tolerance, 0.01 * 25);
  EXPECT_EQ(metric(r, "occupancy.s")->tolerance_rule, "1% of |base mean|");
  EXPECT_DOUBLE_EQ(metric(r, "swing.s")->tolerance, 0.25);  // the policy-qualified one wins
  EXPECT_EQ(metric(r, "swing.s")->tolerance_rule, "absolute");
  EXPECT_DOUBLE_EQ(metric(r, "incentive.s")->tolerance, 0.1 * std::sqrt(2 * 1.1 * 1.1));
  EXPECT_EQ(metric(r, "incentive.s")->tolerance_rule, "10% of base std");
  EXPECT_FALSE(metric(r, "occupancy.s")->paired);  // seeds 1 and 2
  const auto refused = [](std::vector<std::string> texts) {
    GateSettings g;
    try {
      analysis::set_tolerances(g, texts);
    } catch (const scenario::InputError& e) {
      return e.problems().at(0).to_string();
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(refused({"5"}), "command line: --tolerance: expected P% (relative) or NAME=ABS (absolute, for metric "
                            "NAME), e.g. 5% or metric.cbd_vehicle_km=2.5, with a finite number >= 0, found '5'");
  EXPECT_NE(refused({"a=-1"}).find("found 'a=-1'"), std::string::npos);
  EXPECT_NE(refused({"a=inf"}).find("found 'a=inf'"), std::string::npos);
  EXPECT_NE(refused({"=1"}).find("expected a metric's name before '='"), std::string::npos);
  EXPECT_NE(refused({"5%", "6%"}).find("expected one default tolerance"), std::string::npos);
  EXPECT_NE(refused({"a=1", "a=2"}).find("expected one tolerance per metric, found a again"), std::string::npos);
}

TEST(Gate, ChangedAndInconclusiveVerdicts) {
  // Paired (same seed, same runs): differences 1.0, 1.2, 0.8, 1.1, 0.9: mean 1, sd 0.158, se 0.0707.
  const RunTable base = table({{"occupancy.s", {20, 22, 24, 26, 28}}});
  const RunTable up = table({{"occupancy.s", {21, 23.2, 24.8, 27.1, 28.9}}});
  GateSettings s;
  analysis::set_tolerances(s, {"occupancy.s=0.5"});
  GateReport r = analysis::gate(base, up, s);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(metric(r, "occupancy.s")->verdict, MetricVerdict::changed);
  EXPECT_EQ(r.verdict_line, "verdict: changed: controlled/occupancy.s by +1 [0.8037, 1.196] beyond its tolerance 0.5");
  // Within a tolerance of 2: equivalent; at 1.1, undecided, and the runs to decide are TOST's (the
  // observed difference is within it): the (1 - 2 alpha) interval must fit in the 0.1 left.
  analysis::set_tolerances(s = {}, {"occupancy.s=2"});
  EXPECT_EQ(analysis::gate(base, up, s).exit_code, 0);
  analysis::set_tolerances(s = {}, {"occupancy.s=1.1"});
  r = analysis::gate(base, up, s);
  EXPECT_EQ(r.exit_code, 3) << analysis::format_gate_report(r);
  const auto* m = metric(r, "occupancy.s");
  EXPECT_EQ(m->verdict, MetricVerdict::undecided);
  EXPECT_EQ(m->runs_needed,
            stats::runs_needed(m->difference.std, 1.1 - std::abs(m->difference.mean), 1.0 - 2.0 * (1.0 - 0.95)));
  ASSERT_TRUE(r.more_runs);
  EXPECT_EQ(*r.more_runs, *m->runs_needed - 5);
  EXPECT_EQ(r.verdict_line, "verdict: inconclusive: about " + std::to_string(*r.more_runs) +
                                " more runs needed (per result, for controlled/occupancy.s); 1 of 1 metrics undecided: "
                                "controlled/occupancy.s");
}

// ---- Validation on the abstract plant ----------------------------------------------------------------
//
// The paper's drivers under the tuned controllers (scenarios/paper-tuned.yaml: a stable loop that settles
// in ~9 steps), kSteps steps per run, window kSteps/2..kSteps-1 as ensemble's. BASE of gate i has seed
// 1 + i, NEW seed 1001 + i: other random numbers, so the gate takes Welch's intervals.

constexpr std::size_t kSteps = 40;
// 400 gates: a rate's binomial standard error is 1.1 % at 5 %. 10 runs per result give the detection
// study a power of ~97 % (below).
constexpr std::size_t kGates = 400;
constexpr std::size_t kRunsPerResult = 10;
constexpr double kReferenceChange = 1.5;

const scenario::Scenario& tuned() {
  static const scenario::Scenario s =
      scenario::load_scenario(ergopark::test_support::source_path("scenarios/paper-tuned.yaml"));
  return s;
}

// tuned() with suburb1's reference raised by kReferenceChange.
const scenario::Scenario& changed() {
  static const scenario::Scenario s = [] {
    std::string text = ergopark::test_support::text_of("scenarios/paper-tuned.yaml");
    const std::size_t at = text.find("reference: 25\n");  // suburb1's
    if (at == std::string::npos) throw std::logic_error("paper-tuned.yaml: no reference: 25");
    text.replace(at, 13, "reference: " + std::to_string(25.0 + kReferenceChange));
    return scenario::parse_scenario(text, "paper-tuned-changed.yaml");
  }();
  return s;
}

// runs x kSteps of s's controlled loop from seed, through runs.csv's text as ensemble writes it.
RunTable ensemble_table(const scenario::Scenario& s, std::size_t runs, std::uint64_t seed) {
  loop::EnsembleOptions o;
  o.runs = runs;
  o.steps = kSteps;
  o.seed = seed;
  o.threads = 2;
  o.runs_per_batch = std::max<std::size_t>(1, (runs + 1) / 2);  // both cores even for one small ensemble
  o.window_from = kSteps / 2;
  const loop::FeedbackLoop fl = s.feedback_loop();
  const loop::SignalLayout layout = s.signal_layout();
  const loop::StepStatistics stats = loop::run_ensemble(
      fl, [&s] { return std::make_unique<ergopark::abstract::AbstractPlant>(s.classes); }, layout, o);
  const app::RunRows rows{"controlled", &stats};
  RunTable t = analysis::parse_run_table(app::runs_csv(loop::RunWindow::columns(fl, layout), {&rows, 1}),
                                    "seed " + std::to_string(seed));
  t.seed = seed;
  return t;
}

double binomial_se(double p, std::size_t n) { return std::sqrt(p * (1.0 - p) / static_cast<double>(n)); }

// BASE against NEW of the same scenario with other seeds: every difference is noise, so a "changed" is a
// false alarm. At the default tolerance (5 %) the noise must clear the tolerance; at a tolerance of 0, the
// worst case, the beyond-tolerance tests are plain t tests and Holm alone holds the family-wise rate at
// alpha over the 9 metrics (3 occupancies, 2 incentives, 2 swings, 2 RMS errors; correlated).
// Measured (seeds 1..400 against 1001..1400): 3 of 400 (0.75 %) at 5 %, all on swing or rms_error, whose
// tolerance is ~0.5 standard errors at 10 runs; 13 of 400 (3.25 %) at 0. At 5 % the other 397 gates are
// inconclusive, not equivalent: the swings and RMS errors need hundreds of runs to show equivalence within
// 5 % (the occupancies and incentives are equivalent in every gate).
TEST(GateValidation, FalseAlarmsBetweenSeedsAtMostAlpha) {
  GateSettings zero;
  analysis::set_tolerances(zero, {"0%"});
  std::size_t alarms = 0, alarms_zero = 0, equivalent = 0, inconclusive = 0;
  for (std::size_t i = 0; i < kGates; ++i) {
    const RunTable base = ensemble_table(tuned(), kRunsPerResult, 1 + i);
    const RunTable next = ensemble_table(tuned(), kRunsPerResult, 1001 + i);
    const GateReport r = analysis::gate(base, next, GateSettings{});
    ASSERT_NE(r.exit_code, 2) << analysis::format_gate_report(r);
    ASSERT_EQ(r.metrics.size(), 9U);
    ASSERT_FALSE(r.metrics[0].paired);  // other seeds: Welch
    alarms += r.exit_code == 1;
    equivalent += r.exit_code == 0;
    inconclusive += r.exit_code == 3;
    alarms_zero += analysis::gate(base, next, zero).exit_code == 1;
  }
  const double n = static_cast<double>(kGates), alpha = 1.0 - analysis::kDefaultGateConfidence;
  const double rate = static_cast<double>(alarms) / n, rate_zero = static_cast<double>(alarms_zero) / n;
  std::cout << "[ gate     ] false alarms over " << kGates << " gates of " << kRunsPerResult
            << " runs per result (seeds s, s + 1000): " << 100.0 * rate << " % at the default 5 % tolerance ("
            << 100.0 * static_cast<double>(equivalent) / n << " % equivalent, "
            << 100.0 * static_cast<double>(inconclusive) / n << " % inconclusive), " << 100.0 * rate_zero
            << " % at a tolerance of 0 (alpha " << 100.0 * alpha << " %)\n";
  RecordProperty("false_alarms_default_tolerance", static_cast<int>(alarms));
  RecordProperty("false_alarms_zero_tolerance", static_cast<int>(alarms_zero));
  RecordProperty("gates", static_cast<int>(kGates));
  // The worst case may exceed alpha only by sampling error: 2 binomial standard errors of a rate of alpha
  // over kGates gates (1.1 % at 400), a margin a calibrated gate exceeds with probability ~2.5 %.
  EXPECT_LE(rate_zero, alpha + 2.0 * binomial_se(alpha, kGates));
  // At 5 % the noise must clear the tolerance as well; the same margin.
  EXPECT_LE(rate, alpha + 2.0 * binomial_se(alpha, kGates));
}

// A real change: suburb1's reference 25 -> 25 + kReferenceChange moves occupancy.suburb1 by a true effect
// measured first on a large paired ensemble (common random numbers: 1.441, se 0.0015); that metric's
// tolerance is set to half of it, so the gates face a change of twice the tolerance (every other metric
// keeps the default 5 %). Measured: detected in 384 of 400 gates (96 %); the design's power by the normal
// approximation is 98.9 % (the t quantiles at ~18 df and the estimated spreads cost the rest).
TEST(GateValidation, DetectsAChangeOfTwiceTheTolerance) {
  const std::size_t truth_runs = 4000;
  const RunTable base = ensemble_table(tuned(), truth_runs, 7), next = ensemble_table(changed(), truth_runs, 7);
  const std::vector<double>& b = *base.policies[0].find("occupancy.suburb1");
  const std::vector<double>& c = *next.policies[0].find("occupancy.suburb1");
  const stats::Interval effect = stats::paired_interval(c, b, 0.95);
  ASSERT_LT(effect.se, 0.01 * std::abs(effect.mean));
  const double tolerance = 0.5 * std::abs(effect.mean);
  GateSettings settings;
  settings.tolerances["occupancy.suburb1"] = analysis::Tolerance{tolerance, false};

  // The design's power (normal approximation): the beyond test of that metric at Holm's first level
  // alpha / 9 (its p-value is the smallest) must see the difference 2 tolerance clear the tolerance.
  const double alpha = 1.0 - analysis::kDefaultGateConfidence, runs = static_cast<double>(kRunsPerResult);
  const double se = std::hypot(stats::mean_std(b).std, stats::mean_std(c).std) / std::sqrt(runs);
  const double z = stats::t_quantile(1.0 - alpha / 9.0, std::numeric_limits<double>::infinity());
  const double power = 0.5 * std::erfc(-(tolerance / se - z) / std::sqrt(2.0));

  std::size_t detected = 0, changed_verdicts = 0;
  for (std::size_t i = 0; i < kGates; ++i) {
    const GateReport r =
        analysis::gate(ensemble_table(tuned(), kRunsPerResult, 1 + i), ensemble_table(changed(), kRunsPerResult, 1001 + i),
                  settings);
    ASSERT_NE(r.exit_code, 2) << analysis::format_gate_report(r);
    detected += metric(r, "occupancy.suburb1")->verdict == MetricVerdict::changed;
    changed_verdicts += r.exit_code == 1;
  }
  const double rate = static_cast<double>(detected) / static_cast<double>(kGates);
  std::cout << "[ gate     ] true effect on occupancy.suburb1 " << effect.mean << " (se " << effect.se
            << "), tolerance " << tolerance << "; detected in " << 100.0 * rate << " % of " << kGates << " gates of "
            << kRunsPerResult << " runs per result (verdict changed in "
            << 100.0 * static_cast<double>(changed_verdicts) / static_cast<double>(kGates)
            << " %); the design's power ~" << 100.0 * power << " %\n";
  RecordProperty("detected", static_cast<int>(detected));
  RecordProperty("gates", static_cast<int>(kGates));
  EXPECT_GT(power, 0.95);
  // 90 % lies 6 binomial standard errors (1 % at 96 % over 400 gates) below the rate measured.
  EXPECT_GE(rate, 0.9);
}

}  // namespace
