// Statistical validation of the comparison machinery (analysis/comparison.hpp, stats/output_analysis.hpp) on
// the abstract plant, where the truth is cheap: "validated, not assumed". The truth of every mean is a
// very large ensemble (its own seed); then many independent compares, each computing its intervals
// exactly as `compare` does (analysis::observations of a PolicyOutcome, then stats::paired_interval /
// mean_interval), must cover it at the nominal rate; Kim & Nelson's selection must pick the best with
// the probability it promises when the best is better by exactly delta; and check_precision's "met" must
// mean the intervals are that narrow. Seeds are fixed, so each rate is one deterministic number; the
// tolerances are a few binomial standard errors, so a correct procedure passes with near certainty and
// one that misses by more than the stated margin fails.
#include "abstract/abstract_plant.hpp"
#include "analysis/comparison.hpp"
#include "choice/response.hpp"
#include "loop/ensemble.hpp"
#include "policy/fixed.hpp"
#include "scenario/scenario.hpp"
#include "stats/output_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ergopark {
namespace {

// A cheap scenario: 80 drivers, two suburbs, 60 steps with the window from step 30. p0 sits at about
// pi* (occupancies ~20 and ~25, the references); p1, p3 and p4 are small offsets from it, so their RMS
// errors differ from p0's by a fraction of one run's spread (a hard selection); `controlled` (the lag
// controllers, kappa ~ 0.5 / J) adds within-run dynamics to the coverage check.
const std::string kScenario = R"(name: validation
plant: {type: abstract}
city: city
suburbs:
  - name: suburb1
    reference: 20
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.0033, feedforward: 5.094}
    filter: {type: delay, steps: 1, initial: reference}
  - name: suburb2
    reference: 25
    controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.0029, feedforward: 6.066}
    filter: {type: delay, steps: 1, initial: reference}
classes:
  - name: commuters
    count: 80
    bias: 35
    incentive_weight: 10
    utility: {suburb1: -51.5, suburb2: -61, city: -35}
ensemble: {runs: 10, steps: 60, seed: 1}
policies:
  - {name: p0, type: fixed, incentive: {suburb1: 5.094, suburb2: 6.066}}
  - {name: p1, type: fixed, incentive: {suburb1: 5.102, suburb2: 6.066}}
  - {name: p3, type: fixed, incentive: {suburb1: 5.08, suburb2: 6.05}}
  - {name: p4, type: fixed, incentive: {suburb1: 5.086, suburb2: 6.066}}
)";

constexpr std::size_t kSteps = 60, kWindowFrom = 30;
constexpr double kConfidence = 0.95;
// The truth: 40000 runs per policy, from a seed no replication uses (those use seeds below 100000).
constexpr std::size_t kTruthRuns = 40000;
constexpr std::uint64_t kTruthSeed = 1'000'003;

const scenario::Scenario& validation() {
  static const scenario::Scenario s = scenario::parse_scenario(kScenario, "validation.yaml");
  return s;
}

// Whole batches of the abstract plant's size, as `compare` extends (commands.cpp's whole_batches).
std::size_t whole_batches(std::size_t runs) {
  return (runs + loop::kRunsPerBatch - 1) / loop::kRunsPerBatch * loop::kRunsPerBatch;
}

// Runs [0, runs) of `policy` from `seed` (run r draws from make_rng(seed, r): common random numbers
// across policies), as `compare` runs them. With `resume` (whole batches of an earlier call with the same
// seed) only the new batches run, as `compare --resume` extends a checkpoint.
analysis::PolicyOutcome run_policy(const std::string& policy, std::size_t runs, std::uint64_t seed, std::size_t threads,
                              std::optional<loop::StepStatistics> resume = std::nullopt) {
  const scenario::Scenario& s = validation();
  loop::EnsembleOptions o;
  o.runs = runs;
  o.steps = kSteps;
  o.seed = seed;
  o.threads = threads;
  o.window_from = kWindowFrom;
  o.runs_per_batch = loop::kRunsPerBatch;
  if (resume) {
    o.resume_batches = resume->runs() / loop::kRunsPerBatch;
    o.resume = std::move(resume);
  }
  const loop::SignalLayout layout = s.signal_layout(s.plant_metrics());
  const loop::FeedbackLoop feedback = s.feedback_loop(policy);
  loop::StepStatistics stats = loop::run_ensemble(
      feedback, [&s] { return std::make_unique<abstract::AbstractPlant>(s.classes, std::nullopt, s.events.classes); },
      layout, o);
  return analysis::PolicyOutcome{policy, layout, std::move(stats)};
}

analysis::Observations observe(const std::string& policy, std::size_t runs, std::uint64_t seed) {
  return analysis::observations(validation(), run_policy(policy, runs, seed, 1));
}

const std::vector<double>& values(const analysis::Observations& o, const std::string& metric) {
  const std::vector<double>* x = o.find(metric);
  if (!x) throw std::invalid_argument("no metric " + metric);
  return *x;
}

// The truth ensemble's observations of a policy (computed once per process).
const analysis::Observations& truth(const std::string& policy) {
  static std::map<std::string, analysis::Observations> cache;
  auto it = cache.find(policy);
  if (it == cache.end())
    it = cache.emplace(policy, analysis::observations(validation(), run_policy(policy, kTruthRuns, kTruthSeed, 2))).first;
  return it->second;
}

// One interval's hits against its truth over the replications.
struct Coverage {
  std::string what;
  double truth = 0.0, truth_se = 0.0;  // the truth ensemble's estimate and its Monte Carlo standard error
  std::size_t covered = 0, total = 0;
  double half_width_sum = 0.0;
  void add(const stats::Interval& i) {
    ASSERT_TRUE(i.has_interval);
    covered += i.low <= truth && truth <= i.high ? 1 : 0;
    ++total;
    half_width_sum += i.half_width();
  }
  double rate() const { return static_cast<double>(covered) / static_cast<double>(total); }
  double mean_half_width() const { return half_width_sum / static_cast<double>(total); }
};

Coverage own_coverage(const std::string& policy, const std::string& metric) {
  const stats::Interval t = stats::mean_interval(values(truth(policy), metric), kConfidence);
  return Coverage{policy + " " + metric, t.mean, t.se};
}

Coverage difference_coverage(const std::string& a, const std::string& b, const std::string& metric) {
  // The truth of the difference is itself paired (the truth ensembles share kTruthSeed): its standard
  // error is that of the differences, far below the unpaired one.
  const stats::Interval t = stats::paired_interval(values(truth(a), metric), values(truth(b), metric), kConfidence);
  return Coverage{a + " - " + b + " " + metric, t.mean, t.se};
}

TEST(ComparisonValidation, TruthEnsembleMatchesTheLogitModel) {
  // The truth is checked before it is trusted: under a fixed incentive every step past 0 is an independent
  // logit draw, so occupancy's true mean is the model's expected occupancy (choice::response). The
  // ensemble's mean must lie within 4 of its standard errors of it (a false alarm ~6e-5 per check).
  const scenario::Scenario& s = validation();
  for (const auto& named : s.policies) {
    const auto* fixed = dynamic_cast<const policy::FixedPolicy*>(named.policy.get());
    if (!fixed || named.name == "none") continue;
    const choice::Response r = choice::response(s.population(), fixed->incentive());
    for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
      const std::string metric = "occupancy." + s.suburbs[j].name;
      const stats::Interval t = stats::mean_interval(values(truth(named.name), metric), kConfidence);
      std::cout << named.name << " " << metric << ": truth " << t.mean << " (se " << t.se << "), model "
                << r.expected(static_cast<Eigen::Index>(j)) << "\n";
      EXPECT_NEAR(t.mean, r.expected(static_cast<Eigen::Index>(j)), 4.0 * t.se) << named.name << " " << metric;
    }
  }
}

TEST(ComparisonValidation, CompareIntervalsCoverTheTruth) {
  // 2000 independent compares (seeds 1..2000) of p0, p1 and controlled, 10 runs each, intervals as
  // `compare` computes them: each policy's mean interval, and the paired differences against p0 (the
  // role of `none`), of suburb1's occupancy and of the ranking metric.
  constexpr std::size_t kCompares = 2000, kRuns = 10;
  const std::vector<std::string> policies{"p0", "p1", "controlled"};
  const std::vector<std::string> metrics{"occupancy.suburb1", analysis::kRankingMetric};
  std::vector<Coverage> own, diff;
  for (const auto& m : metrics) {
    for (const auto& p : policies) own.push_back(own_coverage(p, m));
    for (std::size_t p = 1; p < policies.size(); ++p) diff.push_back(difference_coverage(policies[p], "p0", m));
  }
  for (std::size_t c = 0; c < kCompares; ++c) {
    std::vector<analysis::Observations> obs;
    for (const auto& p : policies) obs.push_back(observe(p, kRuns, 1 + c));
    for (std::size_t m = 0; m < metrics.size(); ++m) {
      const auto& base = values(obs[0], metrics[m]);
      for (std::size_t p = 0; p < policies.size(); ++p) {
        const auto& x = values(obs[p], metrics[m]);
        ASSERT_EQ(x.size(), kRuns);
        own[m * policies.size() + p].add(stats::mean_interval(x, kConfidence));
        if (p > 0) diff[m * (policies.size() - 1) + p - 1].add(stats::paired_interval(x, base, kConfidence));
      }
    }
  }
  // Coverage of a correct 95 % interval over M = 2000 independent compares has binomial standard error
  // sqrt(0.95 * 0.05 / 2000) = 0.0049: the +-2.5 % band is 5.1 of them (a correct interval does not
  // fail it, and 20000-compare runs of p0's occupancy gave 94.7 % and 95.0 %).
  // The truth's own Monte Carlo error must be negligible against the intervals: its standard error is
  // sd / sqrt(40000), the intervals' half-width t(0.975, 9) sd / sqrt(10) = 0.72 sd, a ratio of ~0.007;
  // required below 0.02, where moving the truth by it shifts coverage by well under 0.1 %.
  // The ranking metric's run values are slightly skewed (skewness ~0.15: roots of mean squares), so its t
  // intervals at n = 10 sit a little under 95 % (94.8 % over 40000 compares in a one-off check), within the band.
  for (const std::vector<Coverage>* group : {&own, &diff})
    for (const Coverage& c : *group) {
      std::cout << "coverage of " << c.what << ": " << 100.0 * c.rate() << " % of " << c.total << " (truth " << c.truth
                << ", se " << c.truth_se << "; mean half-width " << c.mean_half_width() << ")\n";
      RecordProperty("coverage " + c.what, std::to_string(c.rate()));
      EXPECT_NEAR(c.rate(), kConfidence, 0.025) << c.what;
      EXPECT_LT(c.truth_se, 0.02 * c.mean_half_width()) << c.what;
    }
}

// One selection by Kim & Nelson's procedure among `policies` on common random numbers from `seed`, its
// observations made as `compare --select-best` makes them: a policy that needs more runs gets them in
// whole batches of 16 (runs_per_batch), only the new batches run (resumed from what it has).
struct Replication {
  analysis::Selection selection;
  std::size_t runs_made = 0;
  std::vector<std::optional<analysis::PolicyOutcome>> outcomes;  // per policy, once observed
};

Replication select(const std::vector<std::string>& policies, const analysis::SelectionRequest& request, std::uint64_t seed) {
  Replication rep;
  rep.outcomes.resize(policies.size());
  std::vector<std::vector<double>> cached(policies.size());
  const auto more = [&](std::size_t p, std::size_t runs) -> const std::vector<double>& {
    std::optional<analysis::PolicyOutcome>& o = rep.outcomes[p];
    if (!o || o->stats.runs() < runs) {
      const std::size_t target = std::min(request.max_runs, whole_batches(runs));
      std::optional<loop::StepStatistics> resume;
      if (o) resume = std::move(o->stats);
      o = run_policy(policies[p], target, seed, 1, std::move(resume));
      cached[p] = values(analysis::observations(validation(), *o), request.metric);
    }
    return cached[p];
  };
  rep.selection = analysis::select_best(request, policies.size(), more);
  for (const auto& o : rep.outcomes) rep.runs_made += o ? o->stats.runs() : 0;
  return rep;
}

TEST(ComparisonValidation, SelectBestFindsTheBestWithTheConfidenceItPromises) {
  // The metric is the ranking metric (smaller is better). The truth ensembles rank the policies; delta is
  // set to exactly the measured gap between the best and the second best, the hardest configuration the
  // guarantee covers (the others are 2 and 3 deltas away). The gap's Monte Carlo standard error (paired
  // over 40000 runs) is ~1.6 % of it, so the true gap is delta to within a few per cent and the probability
  // of correct selection (continuous in the gap) is unaffected.
  const std::vector<std::string> policies{"p0", "p1", "p3", "p4"};
  const std::string metric = analysis::kRankingMetric;
  std::vector<double> means;
  for (const auto& p : policies) means.push_back(stats::mean_std(values(truth(p), metric)).mean);
  std::vector<std::size_t> order(policies.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return means[a] < means[b]; });
  const std::size_t best = order[0], second = order[1];
  const stats::Interval gap = stats::paired_interval(values(truth(policies[second]), metric),
                                                     values(truth(policies[best]), metric), kConfidence);
  const double delta = gap.mean;
  for (std::size_t i = 0; i < policies.size(); ++i)
    std::cout << policies[i] << ": true mean " << metric << " " << means[i] << "\n";
  std::cout << "best " << policies[best] << ", second " << policies[second] << ": delta = " << delta << " (se "
            << gap.se << ", sd of the differences " << gap.std << ")\n";
  ASSERT_GT(gap.mean, 20.0 * gap.se);  // the best is the best beyond doubt, and delta is known to ~5 %

  constexpr std::size_t kReplications = 400;
  analysis::SelectionRequest request{kConfidence, metric, true, delta, 10, 1000};
  std::size_t correct = 0, truncated = 0;
  double spent = 0.0, made = 0.0, fixed = 0.0;
  for (std::size_t rep = 0; rep < kReplications; ++rep) {
    Replication r = select(policies, request, 50'000 + rep);
    correct += r.selection.selected_index == best ? 1 : 0;
    truncated += r.selection.truncated ? 1 : 0;
    spent += static_cast<double>(r.selection.runs_spent);
    made += static_cast<double>(r.runs_made);
    fixed += static_cast<double>(r.selection.fixed_design_runs);
    if (rep == 0) {
      // Extending by resumed batches gives exactly the ensemble of those runs from scratch.
      const analysis::PolicyOutcome& o = *r.outcomes[best];
      EXPECT_EQ(values(analysis::observations(validation(), o), metric),
                values(observe(policies[best], o.stats.runs(), 50'000), metric));
    }
  }
  const double n = static_cast<double>(kReplications);
  const double pcs = static_cast<double>(correct) / n;
  std::cout << "PCS " << 100.0 * pcs << " % of " << kReplications << " (truncated " << truncated
            << "); mean runs spent " << spent / n << ", made " << made / n << ", fixed design " << fixed / n << "\n";
  RecordProperty("pcs", std::to_string(pcs));
  RecordProperty("mean_runs_spent", std::to_string(spent / n));
  RecordProperty("mean_runs_made", std::to_string(made / n));
  RecordProperty("mean_fixed_design_runs", std::to_string(fixed / n));
  // PCS >= 95 % is a one-sided claim: at exactly 95 % over 400 replications its binomial standard error is
  // sqrt(0.95 * 0.05 / 400) = 0.0109; 3 of them below (0.917) fails a correct procedure with probability
  // ~1e-3. KN is conservative, so it should sit well above.
  EXPECT_GE(pcs, kConfidence - 3.0 * std::sqrt(kConfidence * (1.0 - kConfidence) / n));
  EXPECT_EQ(truncated, 0U);  // max_runs 1000 is far beyond the truncation point: every selection guaranteed
  // Elimination must save runs against the fixed design with the same guarantee (on average).
  EXPECT_LT(spent / n, fixed / n);
}

// The precisions `compare --precision` is asked for, on the metrics named: every named interval (each
// policy's mean and its difference against none) must be that narrow once check_precision says met.
struct PrecisionCase {
  analysis::Precision precision;
  std::vector<std::string> metrics;
};

TEST(ComparisonValidation, CheckPrecisionMetMeansTheIntervalsAreThatNarrow) {
  const std::vector<PrecisionCase> cases{{{0.02, true}, {analysis::kRankingMetric, "to_city"}},
                                         {{0.1, false}, {"occupancy.suburb1"}}};
  const std::vector<std::string> policies{"none", "p0", "p1"};  // none first, as compare orders them
  constexpr std::size_t kFirstRuns = 10, kMaxRuns = 2000, kSeeds = 10;
  for (const PrecisionCase& pc : cases)
    for (std::uint64_t seed = 90'001; seed < 90'001 + kSeeds; ++seed) {
      SCOPED_TRACE(testing::Message() << pc.precision.text() << " on " << pc.metrics.front() << ", seed " << seed);
      const auto compare = [&](std::size_t runs) {
        std::vector<analysis::Observations> obs;
        for (const auto& p : policies) obs.push_back(observe(p, runs, seed));
        return obs;
      };
      // Too few runs: not met, and more runs needed than were made.
      std::size_t runs = kFirstRuns;
      std::vector<analysis::Observations> obs = compare(runs);
      analysis::PrecisionCheck check = analysis::check_precision(obs, pc.metrics, pc.precision, kConfidence);
      EXPECT_FALSE(check.met);
      EXPECT_GT(check.runs_needed, runs);
      // Rounds as compare runs them (whole batches, at least one more run), from scratch with the same seed:
      // what extending yields, since run r depends only on (seed, r).
      std::size_t rounds = 0;
      while (!check.met && runs < kMaxRuns) {
        runs = std::min(kMaxRuns, whole_batches(std::max(check.runs_needed, runs + 1)));
        obs = compare(runs);
        check = analysis::check_precision(obs, pc.metrics, pc.precision, kConfidence);
        ++rounds;
      }
      ASSERT_TRUE(check.met) << runs << " runs";
      EXPECT_EQ(check.runs_needed, runs);  // met: no more than the runs made
      std::cout << pc.precision.text() << ", seed " << seed << ": met after " << runs << " runs (" << rounds
                << " rounds)\n";
      // Met means every named interval is that narrow: recomputed here, as comparison.md states them.
      for (const std::string& m : pc.metrics) {
        const auto& base = values(obs[0], m);
        const double base_mean = stats::mean_std(base).mean;
        for (std::size_t p = 0; p < policies.size(); ++p) {
          const auto& x = values(obs[p], m);
          const stats::Interval own = stats::mean_interval(x, kConfidence);
          EXPECT_LE(own.half_width(), pc.precision.half_width(own.mean)) << policies[p] << " " << m;
          if (p == 0) continue;
          const stats::Interval d = stats::paired_interval(x, base, kConfidence);
          EXPECT_LE(d.half_width(), pc.precision.half_width(base_mean)) << policies[p] << " - none " << m;
        }
      }
    }
}

}  // namespace
}  // namespace ergopark
