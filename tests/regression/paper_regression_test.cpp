// The paper's Section IV ensemble, reduced, against stored expectations.
//
// The run is deterministic (fixed seed; results independent of the thread count), so the stored summary
// means and standard deviations are compared with a tight tolerance: any change in these numbers must be a
// deliberate change of the model, the sampler or the random streams. It is a change detector: the file is
// written by this binary, so it says that results moved, not that they are right; the independent check
// is regression.paper_cross_check_numpy (tools/cross_check_paper.py against tools/paper_numpy.py).
//
// To regenerate tests/regression/paper_expected.json after such a deliberate change, run
//   ERGOPARK_UPDATE_EXPECTED=1 ctest --preset dev -L regression
// (or run the paper_regression_test binary with that variable set), review the diff, and commit it.
#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

namespace scenario = ergopark::scenario;
using ergopark::app::SignalSummary;

constexpr std::size_t kRuns = 200, kSteps = 200, kThreads = 2;
constexpr std::uint64_t kSeed = 7;
// Relative tolerance for the stored numbers, |got - expected| <= kTolerance * max(1, |expected|); the max
// keeps it meaningful for mean errors near zero. Only floating-point reordering by a compiler could move
// these numbers, and by far less than this.
constexpr double kTolerance = 1e-9;

const std::filesystem::path& expected_path() {
  static const std::filesystem::path path = ergopark::test_support::source_path("tests/regression/paper_expected.json");
  return path;
}

bool regression_signal(const std::string& name) {
  return name.rfind("incentive.", 0) == 0 || name.rfind("error.", 0) == 0 || name.rfind("occupancy.", 0) == 0;
}

// The summary (mean and std over steps K/2..K-1) of the reduced paper ensemble, computed once.
const std::vector<SignalSummary>& paper_summary() {
  static const std::vector<SignalSummary> summary = [] {
    const scenario::Scenario s = scenario::load_scenario(ergopark::test_support::source_path("scenarios/paper.yaml"));
    ergopark::loop::EnsembleOptions options;
    options.runs = kRuns;
    options.steps = kSteps;
    options.seed = kSeed;
    options.threads = kThreads;
    const auto layout = s.signal_layout();
    const auto stats = ergopark::loop::run_ensemble(
        s.feedback_loop(), [&s] { return std::make_unique<ergopark::abstract::AbstractPlant>(s.classes); }, layout,
        options);
    return ergopark::app::summarise(layout, stats);
  }();
  return summary;
}

const SignalSummary& signal(const std::string& name) {
  for (const auto& entry : paper_summary())
    if (entry.name == name) return entry;
  throw std::runtime_error("no signal " + name);
}

void write_expected() {
  nlohmann::json signals = nlohmann::json::object();
  for (const auto& entry : paper_summary())
    if (regression_signal(entry.name)) signals[entry.name] = {{"mean", entry.mean}, {"std", entry.std}};
  const nlohmann::json expected = {
      {"about", "Summary (app::summarise: steps K/2..K-1) of scenarios/paper.yaml reduced; written by "
                "tests/regression/paper_regression_test.cpp with ERGOPARK_UPDATE_EXPECTED=1"},
      {"runs", kRuns},
      {"steps", kSteps},
      {"seed", kSeed},
      {"threads", kThreads},
      {"signals", signals}};
  std::ofstream out(expected_path());
  out << expected.dump(2) << "\n";
  ASSERT_TRUE(out.good()) << "cannot write " << expected_path();
}

bool updating() {
  const char* update = std::getenv("ERGOPARK_UPDATE_EXPECTED");
  return update != nullptr && std::string(update) == "1";
}

TEST(PaperRegression, SummaryMatchesStoredExpectations) {
  if (updating()) {
    write_expected();
    GTEST_SKIP() << "ERGOPARK_UPDATE_EXPECTED=1: rewrote " << expected_path() << "; review and commit it";
  }
  std::ifstream in(expected_path());
  ASSERT_TRUE(in.good()) << "missing " << expected_path() << " (generate it with ERGOPARK_UPDATE_EXPECTED=1)";
  const nlohmann::json expected = nlohmann::json::parse(in);
  ASSERT_EQ(expected.at("runs").get<std::size_t>(), kRuns);
  ASSERT_EQ(expected.at("steps").get<std::size_t>(), kSteps);
  ASSERT_EQ(expected.at("seed").get<std::uint64_t>(), kSeed);

  const auto& stored = expected.at("signals");
  std::size_t compared = 0;
  for (const auto& entry : paper_summary()) {
    if (!regression_signal(entry.name)) continue;
    ASSERT_TRUE(stored.contains(entry.name)) << entry.name << " is not in " << expected_path();
    for (const auto& [field, got] : {std::pair{"mean", entry.mean}, std::pair{"std", entry.std}}) {
      const double want = stored.at(entry.name).at(field).get<double>();
      EXPECT_NEAR(got, want, kTolerance * std::max(1.0, std::abs(want))) << entry.name << "." << field;
    }
    ++compared;
  }
  EXPECT_EQ(compared, stored.size()) << "the stored file lists signals the run no longer produces";
  EXPECT_EQ(compared, 2U + 2U + 3U);
}

TEST(PaperRegression, LongRunOccupancyIsNearTheReferences) {
  // Statistical sanity, independent of the stored file. The paper reports small mean steady-state errors
  // for its lag controllers (no integrator, so not zero). Over steps 100..199 of 200 runs the code gives
  // mean occupancies of about 23.5 (r_1 = 25) and 34.8 (r_2 = 35), the same to within 0.05 for seeds 1..6
  // and for 1000-step runs, although one step's occupancy varies across runs with a std of about 40
  // drivers (gamma = 10 makes the logit steep: drivers move almost all together). We allow 3 drivers: room
  // for the lag controllers' offset of 1.5, while a loop with a wrong sign, gain or filter delay (which
  // leaves the suburbs near 0 or 100, or far off the references) fails by far more.
  const double tolerance = 3.0;
  EXPECT_NEAR(signal("occupancy.suburb1").mean, 25.0, tolerance);
  EXPECT_NEAR(signal("occupancy.suburb2").mean, 35.0, tolerance);
  // The mean error is r - yhat with yhat the delayed occupancy, so it mirrors the occupancy's offset.
  EXPECT_NEAR(signal("error.suburb1").mean, 25.0 - signal("occupancy.suburb1").mean, 0.5);
  EXPECT_NEAR(signal("error.suburb2").mean, 35.0 - signal("occupancy.suburb2").mean, 0.5);
  // Everyone parks somewhere.
  EXPECT_NEAR(signal("occupancy.suburb1").mean + signal("occupancy.suburb2").mean + signal("occupancy.city").mean,
              100.0, 1e-9);
  // Positive incentives are what move drivers out of the City.
  EXPECT_GT(signal("incentive.suburb1").mean, 0.0);
  EXPECT_GT(signal("incentive.suburb2").mean, 0.0);
}

}  // namespace
