#pragma once
// What `ergopark diagnose SCENARIO --out DIR` measures (app/diagnose_command.hpp reads its command
// line): Theorem 1's ergodicity made visible, and a verdict on the design. For an abstract scenario it runs
//   - ensembles of R runs x K steps from several initial distributions of the step-0 choices: the
//     paper's random one (each class's probabilities uniform on the simplex) twice, independently, then
//     everyone in the City and everyone in suburb j, for each j (controllers and filters start at zero in
//     all of them, as in the paper);
//   - one long run of L steps from the random start, of which the first K steps are burn-in;
// and finds, for DIR/diagnose.json,
//   (a) per signal, the ensemble average (each random run's mean over steps K/2..K-1; SE across the 2R
//       runs) against the long run's time average (SE by batch means), and their difference in SEs;
//   (b) per initial distribution and step, the Wasserstein-1 distance between its occupancy distribution
//       across runs and the random reference's (per location; the largest over locations; that averaged
//       over kDistanceWindowSteps steps), the noise level of that distance and the step from which the
//       distance stays at or below it. Noise level: the pooled 2R random runs are split at random into
//       two halves kNoiseSplits times; it is the largest, over splits, of the halves' smoothed distance
//       maximised over steps K/2..K-1, so an ensemble that has forgotten its start stays below it with
//       probability about kNoiseSplits / (kNoiseSplits + 1);
//   (c) the stationary distribution of each occupancy and incentive (long run after burn-in): mean, std,
//       quantiles, histogram;
//   (d) the mixing time: the latest step of (b), and the long run's autocorrelation of each occupancy
//       (integrated time, and memory: the last lag at which |rho| >= 1/e);
// and the verdict:
//   - converges: every start reaches the noise level within K steps and the averages of (a) agree within
//     kAgreementStandardErrors (a loop too slow to leave the common zero start looks converged in (b) but
//     fails (a)); or diverges, when a signal of the long run stops being finite (an unstable controller);
//   - design: each suburb's stationary per-step std of occupancy against the binomial floor
//     sqrt(sum_c N_c p_c (1 - p_c)) at the realised mean shares p_c of each class (what the drivers' own
//     randomness gives at fixed incentives): the worst suburb's ratio up to kGoodSpreadRatio is "good", up
//     to kHerdingSpreadRatio "amplified", beyond "herding";
//   - tracking: whether each suburb's mean occupancy is within its floor of the reference.
// Determinism: ensemble e draws run r from make_rng(seed_e, r): seed_0 = seed for the random reference
// (exactly `ergopark ensemble --runs R --steps K --seed S`), seed_e = mix64(seed ^ mix64(e)) for the
// twin (e = 1), the other starts (2, 3, ...), then the long run (its run 0) and the noise splits (split
// s from run s). Each statistic is computed from its own runs in a fixed order, so the same seed gives
// a byte-identical diagnose.json for any number of threads (the file holds no wall time).
#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace ergopark::analysis {

// The rules of (b) and of the verdict. Distances are smoothed because a single step's distance between
// two ensembles of a few hundred runs jumps by a factor of 2-3.
inline constexpr std::size_t kDistanceWindowSteps = 10;
inline constexpr std::size_t kNoiseSplits = 40;
inline constexpr double kAgreementStandardErrors = 5.0;
inline constexpr double kGoodSpreadRatio = 1.5;
inline constexpr double kHerdingSpreadRatio = 3.0;
inline constexpr std::size_t kMinSteadySteps = 1000;  // of the long run after burn-in, for batch means
inline constexpr std::array<double, 7> kQuantiles = {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99};  // of (c)

struct DiagnoseSettings {
  std::size_t runs = 0, steps = 0, long_steps = 0, threads = 1;  // R, K, L
  std::uint64_t seed = 0;
  std::size_t burn_in() const { return steps; }        // of the long run: the ensembles' horizon
  std::size_t late_from() const { return steps / 2; }  // the ensembles' late window, as summary.json's
};

// The plant steps diagnose takes in all: the total its progress counts to.
std::size_t diagnose_steps(const scenario::Scenario& s, const DiagnoseSettings& settings);

// (a) to (d) and the verdict, as diagnose.json's "verdict", "mixing", "averages", "stationary", "noise"
// and "initial_distributions" (ordered: the verdict before the long per-step series). on_progress gets
// the steps done so far (from any thread). An abstract plant without events (the caller checks);
// loop::Interrupted on SIGINT/SIGTERM.
nlohmann::ordered_json diagnose(const scenario::Scenario& s, const DiagnoseSettings& settings,
                                const std::function<void(std::size_t done)>& on_progress);

}  // namespace ergopark::analysis
