#pragma once
// `ergopark diagnose SCENARIO --out DIR`: Theorem 1's ergodicity made visible, and a verdict on the
// design. For an abstract scenario it runs
//   - ensembles of R runs x K steps from several initial distributions of the step-0 choices: the
//     paper's random one (each class's probabilities uniform on the simplex) twice, independently, then
//     everyone in the City and everyone in suburb j, for each j (controllers and filters start at zero in
//     all of them, as in the paper);
//   - one long run of L steps from the random start, of which the first K steps are burn-in;
// and writes DIR/diagnose.json with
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
// It prints a short summary and the verdict on stdout.
//
// Determinism: ensemble e draws run r from make_rng(seed_e, r): seed_0 = seed for the random reference
// (exactly `ergopark ensemble --runs R --steps K --seed S`), seed_e = mix64(seed ^ mix64(e)) for the
// twin (e = 1), the other starts (2, 3, ...), then the long run (its run 0) and the noise splits (split
// s from run s). Each statistic is computed from its own runs in a fixed order, so the same seed gives
// a byte-identical diagnose.json for any number of threads (the file holds no wall time).
//
// Refused (InputError): SUMO scenarios (the ensembles need hundreds of thousands of plant steps, and a
// SUMO step is a simulated day) and scenarios with events (a loop that changes over time has no
// stationary distribution).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace ergopark::app {

// The paper's herding loop takes about 150-250 steps to forget its start, hence K = 1000 (the paper's own
// horizon); all of it takes a few seconds on two cores.
inline constexpr std::size_t kDefaultRuns = 500;
inline constexpr std::size_t kDefaultSteps = 1000;
inline constexpr std::size_t kDefaultLongSteps = 100000;
// The rules of (b) and of the verdict. Distances are smoothed because a single step's distance between
// two ensembles of a few hundred runs jumps by a factor of 2-3.
inline constexpr std::size_t kDistanceWindowSteps = 10;
inline constexpr std::size_t kNoiseSplits = 40;
inline constexpr double kAgreementStandardErrors = 5.0;
inline constexpr double kGoodSpreadRatio = 1.5;
inline constexpr double kHerdingSpreadRatio = 3.0;

struct DiagnoseArgs {
  std::string scenario;
  std::string out;
  std::optional<std::size_t> runs, steps, long_steps, threads;
  std::optional<std::uint64_t> seed;
  bool quiet = false;
};

// Adds the `diagnose` subcommand to app, parsing into args (which must outlive the parse).
CLI::App* add_diagnose_command(CLI::App& app, DiagnoseArgs& args);

// Runs it (defaults: R = kDefaultRuns, K = kDefaultSteps, L = kDefaultLongSteps, the scenario's seed,
// all cores). Throws
// scenario::InputError for bad arguments or a SUMO scenario, before DIR is created; loop::Interrupted
// on SIGINT/SIGTERM, writing nothing.
int command_diagnose(const DiagnoseArgs& args);

}  // namespace ergopark::app
