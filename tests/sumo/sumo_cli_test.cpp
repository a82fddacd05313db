// `compare` and a fixed-seed regression on networks/small, through the CLI entry point in-process
// (label "sumo"; ctest runs each case in its own process, as libsumo needs).
//
// To regenerate tests/sumo/small_expected.json after a deliberate change of the plant, the network or
// the random streams: ERGOPARK_UPDATE_EXPECTED=1 ctest --preset release -R SumoRegression, then review
// and commit the diff.
#include "analysis/loop_analysis.hpp"
#include "app/commands.hpp"
#include "app/experiment.hpp"
#include "sumo/settings.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

namespace ergopark {
namespace {

namespace fs = std::filesystem;

int cli(std::vector<std::string> args) {
  args.insert(args.begin(), "ergopark");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return app::run_cli(static_cast<int>(argv.size()), argv.data());
}

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = test_support::scratch_path("ergopark_sumo_cli_" + name);
  fs::remove_all(dir);
  return dir;
}

// policy -> signal -> mean, from comparison.csv.
std::map<std::string, std::map<std::string, double>> read_comparison(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("policy,metric,mean,std,n,ci_low,ci_high,vs_none_mean", 0), 0U) << line;
  std::map<std::string, std::map<std::string, double>> table;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string policy, signal, mean;
    std::getline(fields, policy, ',');
    std::getline(fields, signal, ',');
    std::getline(fields, mean, ',');
    table[policy][signal] = std::stod(mean);
  }
  return table;
}

// `compare` on a small scenario: incentives move commuters out of the CBD and cut the search.
void expect_incentives_move_commuters_out_of_the_cbd(const fs::path& scenario, const fs::path& out) {
  ASSERT_EQ(cli({"compare", scenario.string(), "--out", out.string(), "--runs", "1", "--days", "6", "--seed", "2", "-q"}), 0);
  const auto table = read_comparison(out / "comparison.csv");
  ASSERT_TRUE(table.count("none") && table.count("controlled") && table.count("fixed"));
  EXPECT_EQ(table.at("none").at("incentive.suburb1"), 0.0);
  EXPECT_LT(table.at("controlled").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("metric.search_time_h"), table.at("none").at("metric.search_time_h"));
  // comparison.md leads with the trade-off: person-hours door to door beside the CBD's congestion.
  std::ifstream md_file(out / "comparison.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  const std::size_t trade_off = md.find("| policy | person-hours door to door |"), ranking = md.find("Ranked by");
  ASSERT_NE(trade_off, std::string::npos);
  EXPECT_LT(trade_off, ranking);
  EXPECT_NE(md.find("CBD vehicle-km"), std::string::npos);
  // Without persons nobody walks or rides: those columns are left out, not shown as 0.
  EXPECT_EQ(md.find("park-and-ride, min"), std::string::npos);
  EXPECT_EQ(md.find("denied boardings"), std::string::npos);
  EXPECT_EQ(md.find("chargers in use"), std::string::npos);  // nor the chargers' without plant.chargers
  // Nor do the table of every signal show them as 0: it names them as not measured instead.
  EXPECT_EQ(md.find("| metric.walk_min |"), std::string::npos);
  EXPECT_EQ(md.find("| metric.ev_queue |"), std::string::npos);
  EXPECT_NE(md.find("| metric.cbd_vehicle_km |"), std::string::npos);
  EXPECT_NE(md.find("Not measured by this plant, so left out (0 in stats.csv): door_to_door_city_min,"), std::string::npos);
  EXPECT_GT(table.at("none").at("metric.person_hours"), 0.0);
  for (const char* policy : {"none", "controlled", "fixed"}) EXPECT_TRUE(fs::exists(out / policy / "stats.csv"));
}

// scenarios/small.yaml with `plant` lines added (e.g. "  model: meso\n"), its network by absolute path,
// written to dir/name.
fs::path small_with(const fs::path& dir, const std::string& name, const std::string& plant_lines) {
  fs::create_directories(dir);
  std::ifstream in(test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  const std::string edited = std::regex_replace(
      text.str(), std::regex("  type: sumo\n  network: \\.\\./networks/small"),
      "  type: sumo\n" + plant_lines + "  network: " + test_support::source_path("networks/small").string());
  EXPECT_NE(edited.find(plant_lines), std::string::npos);
  std::ofstream(dir / name) << edited;
  return dir / name;
}

// scenarios/small.yaml with `model: meso` (SUMO's mesoscopic model).
fs::path meso_small(const fs::path& dir) { return small_with(dir, "small-meso.yaml", "  model: meso\n"); }

TEST(SumoCompare, IncentivesMoveCommutersOutOfTheCbd) {
  expect_incentives_move_commuters_out_of_the_cbd(test_support::source_path("scenarios/small.yaml"),
                                                  fresh_directory("compare"));
}

TEST(SumoCompare, IncentivesMoveCommutersOutOfTheCbdInMeso) {
  const fs::path dir = fresh_directory("compare_meso");
  expect_incentives_move_commuters_out_of_the_cbd(meso_small(dir), dir / "compare");
}

std::string text_of_file(const fs::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The rows of stats.csv for steps first..last (the header dropped).
std::string stats_rows(const fs::path& file, std::size_t first, std::size_t last) {
  std::ifstream in(file);
  std::string line, rows;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const std::size_t step = std::stoul(line.substr(0, line.find(',')));
    if (step >= first && step <= last) rows += line + "\n";
  }
  return rows;
}

// plant.meso_days (issue 28): the first days run in meso and are exactly an all-meso study's first days
// (same seeds: every state and random stream is the plant's, whatever model comes next); from the switch
// on SUMO runs micro (no --mesosim, its parking rerouters back), on the state the meso days left; and
// summary.json and compare's table say which days ran in which model, compare's window starting at the
// first micro day.
TEST(SumoHybrid, MesoDaysSettleThenMicroDaysMeasure) {
  const fs::path dir = fresh_directory("hybrid");
  const fs::path hybrid = small_with(dir, "small-hybrid.yaml", "  meso_days: 2\n");
  const fs::path meso = meso_small(dir);
  const fs::path micro = test_support::source_path("scenarios/small.yaml");
  for (const auto& [scenario, out] : {std::pair{hybrid, dir / "hybrid"}, std::pair{meso, dir / "meso"},
                                      std::pair{micro, dir / "micro"}})
    ASSERT_EQ(cli({"ensemble", scenario.string(), "--out", out.string(), "--runs", "2", "--days", "4", "--seed", "3",
                   "--sumo-outputs", "-q"}),
              0);
  EXPECT_EQ(stats_rows(dir / "hybrid/stats.csv", 0, 1), stats_rows(dir / "meso/stats.csv", 0, 1));
  EXPECT_FALSE(stats_rows(dir / "hybrid/stats.csv", 0, 1).empty());
  EXPECT_NE(stats_rows(dir / "hybrid/stats.csv", 2, 3), stats_rows(dir / "meso/stats.csv", 2, 3));
  // On small meso parks exactly the numbers micro parks (meso_plant_test), so the meso days leave the
  // controllers, filters and drivers as micro days would have: the micro days are then an all-micro
  // study's, to the byte, unless something of meso leaks across the switch (its routes did).
  EXPECT_EQ(stats_rows(dir / "hybrid/stats.csv", 2, 3), stats_rows(dir / "micro/stats.csv", 2, 3));
  EXPECT_NE(stats_rows(dir / "hybrid/stats.csv", 0, 1), stats_rows(dir / "micro/stats.csv", 0, 1));
  for (int day = 0; day < 4; ++day) {
    const std::string options = text_of_file(dir / "hybrid/sumo/run0" / ("day" + std::to_string(day)) / "sumo_options.txt");
    EXPECT_EQ(options.find("--mesosim") != std::string::npos, day < 2) << "day " << day;
    // meso's junctions hold traffic as micro's do (docs/sumo-plants.md, "Meso that parts less")
    EXPECT_EQ(options.find("--meso-junction-control\ntrue") != std::string::npos, day < 2) << "day " << day;
    EXPECT_EQ(options.find("rerouters.add.xml") != std::string::npos, day >= 2) << "day " << day;
  }
  EXPECT_NE(text_of_file(dir / "hybrid/summary.json").find(R"("day_models": [)"), std::string::npos);
  // A scenario's own choice of junction control stands (SUMO refuses an option given twice).
  ASSERT_EQ(cli({"ensemble", meso.string(), "--out", (dir / "own").string(), "--runs", "1", "--days", "1",
                 "--sumo-outputs", "--sumo-option=--meso-junction-control", "--sumo-option=false", "-q"}),
            0);
  const std::string own = text_of_file(dir / "own/sumo/run0/day0/sumo_options.txt");
  EXPECT_NE(own.find("--meso-junction-control\nfalse"), std::string::npos) << own;
  EXPECT_EQ(own.find("--meso-junction-control\ntrue"), std::string::npos) << own;

  const fs::path compared = dir / "compare";
  ASSERT_EQ(cli({"compare", hybrid.string(), "--out", compared.string(), "--policies", "controlled", "--runs", "1",
                 "--days", "3", "--seed", "3", "-q"}),
            0);
  const std::string md = text_of_file(compared / "comparison.md");
  EXPECT_NE(md.find("Steps 2..2 of 1 runs"), std::string::npos) << md.substr(0, 400);
  EXPECT_NE(md.find("days 0..1 ran in meso (to settle), days 2..2 in micro"), std::string::npos) << md.substr(0, 400);
  // A study with no micro day measures nothing in micro: refused (main's exit 2) before anything runs.
  EXPECT_THROW(cli({"ensemble", hybrid.string(), "--out", (dir / "none").string(), "--days", "2", "-q"}), std::exception);
  EXPECT_FALSE(fs::exists(dir / "none"));
}

// Finite chargers (plant.chargers) put the chargers' share in use and the queue beside the energy in
// comparison.md's trade-off, and among the signals; 2 charge points per suburb for small's 60 electric
// cars, over both days (day 0's random initial choices send electric cars to both suburbs under every
// policy).
TEST(SumoCompare, FiniteChargersShowInTheTradeOff) {
  const fs::path dir = fresh_directory("compare_chargers");
  const fs::path scenario = small_with(dir, "small-chargers.yaml", "  chargers: {suburb1: 2, suburb2: 2}\n");
  ASSERT_EQ(cli({"compare", scenario.string(), "--out", (dir / "compare").string(), "--runs", "1", "--days", "2",
                 "--from-step", "0", "--seed", "2", "-q"}),
            0);
  std::ifstream md_file(dir / "compare" / "comparison.md");
  const std::string md((std::istreambuf_iterator<char>(md_file)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("| charged, kWh | share of chargers in use | EVs waiting for a charger |"), std::string::npos) << md;
  const auto table = read_comparison(dir / "compare" / "comparison.csv");
  for (const char* policy : {"none", "controlled", "fixed"}) {
    EXPECT_GT(table.at(policy).at("metric.charger_occupancy"), 0.0) << policy;
    EXPECT_LE(table.at(policy).at("metric.charger_occupancy"), 1.0) << policy;
  }
  EXPECT_GT(table.at("fixed").at("metric.ev_queue"), 0.0);
}

// Issue 10's SUMO target on the bundled small-events.yaml (a fare rise on day 10, a CBD car park closing
// on day 20), days 15-23 of one run (the scenario's 2 x 30 take ten minutes on a busy CI machine): the tuned
// feedback misses its references by
// less than the fixed incentive set for the old conditions on both suburbs, with no more failed
// parkings; the band rule and the CBD price produce their rows, and the price holds the City nearer its
// target than the suburbs' controllers, which are not aimed at it. Seeded and deterministic; the margins
// measured with 2 runs are wide (8.5 / 7.9 against 48 / 30; 19 against 84 failed; City 6.1 against 7.4).
TEST(SumoEvents, FeedbackBeatsAFixedIncentiveThroughTheEvents) {
  const fs::path out = fresh_directory("events");
  ASSERT_EQ(cli({"compare", test_support::source_path("scenarios/small-events.yaml").string(), "--out", out.string(),
                 "--from-step", "15", "--runs", "1", "--days", "24", "-q"}),
            0);
  const auto table = read_comparison(out / "comparison.csv");
  for (const char* policy : {"none", "controlled", "fixed", "band", "cbd_price"}) ASSERT_TRUE(table.count(policy)) << policy;
  for (const char* suburb : {"rms_error.suburb1", "rms_error.suburb2"})
    EXPECT_LT(table.at("controlled").at(suburb), table.at("fixed").at(suburb)) << suburb;
  EXPECT_LE(table.at("controlled").at("metric.failed_parkings"), table.at("fixed").at("metric.failed_parkings"));
  EXPECT_LT(table.at("cbd_price").at("rms_error.city"), table.at("controlled").at("rms_error.city"));
  EXPECT_GT(table.at("cbd_price").at("fee.city"), 0.0);
  EXPECT_GT(table.at("cbd_price").at("fee_charged"), 0.0);
}

// SUMO is deterministic for a given seed, so the day-by-day summary is compared tightly: any change
// must be deliberate. Relative tolerance 1e-9 (of max(1, |expected|)) only absorbs float formatting.
TEST(SumoRegression, SmallThreeDaysMatchStoredSummary) {
  const fs::path out = fresh_directory("regression");
  ASSERT_EQ(cli({"run", test_support::source_path("scenarios/small.yaml").string(), "--out", out.string(), "--days",
                 "3", "--seed", "5", "-q"}),
            0);
  std::ifstream summary_file(out / "summary.json");
  const nlohmann::json got = nlohmann::json::parse(summary_file).at("signals");
  const fs::path expected_path = test_support::source_path("tests/sumo/small_expected.json");
  if (std::getenv("ERGOPARK_UPDATE_EXPECTED")) {
    std::ofstream(expected_path) << nlohmann::json{{"about", "ergopark run scenarios/small.yaml --days 3 --seed 5: "
                                                             "summary.json signals"},
                                                   {"signals", got}}
                                        .dump(2)
                                 << "\n";
    GTEST_SKIP() << "rewrote " << expected_path;
  }
  std::ifstream expected_file(expected_path);
  ASSERT_TRUE(expected_file) << expected_path;
  const nlohmann::json expected = nlohmann::json::parse(expected_file).at("signals");
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [name, value] : expected.items())
    for (const char* field : {"mean", "std"}) {
      const double e = value.at(field).get<double>();
      EXPECT_NEAR(got.at(name).at(field).get<double>(), e, 1e-9 * std::max(1.0, std::abs(e))) << name << " " << field;
    }
}


// trace.csv as columns: signal -> value per step.
std::map<std::string, std::vector<double>> read_trace(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string value;
    for (std::size_t i = 0; std::getline(fields, value, ','); ++i) columns[names.at(i)].push_back(std::stod(value));
  }
  return columns;
}

// Issue 9's SUMO target for the tuned small.yaml, over days 10-29 of 2 runs: |mean error| <= 5 vehicles
// and a day-to-day swing mean |y[k] - y[k-1]| <= 3x the binomial floor on both suburbs, and fewer failed
// parkings than the fixed incentive. (The paper's gains scaled to small swung by +-150 vehicles: all or
// none of the suburbs.) Tolerances are the issue's; with the design's 1.2x spread the swing of a
// loop at the floor is about 1.13 x 1.2 = 1.4 floors, so 3 floors fails only a loop that herds.
TEST(SumoTuned, SmallHoldsItsReferencesWithSmallDayToDaySwings) {
  const fs::path path = test_support::source_path("scenarios/small.yaml");
  const scenario::Scenario s = scenario::load_scenario(path);
  const std::vector<double> floor = analysis::analyse_loop(s).point.binomial_floor();
  std::vector<double> error_sum(2, 0.0), swing_sum(2, 0.0), controlled_failed;
  std::size_t days_counted = 0;
  for (const char* seed : {"1", "2"}) {
    const fs::path out = fresh_directory(std::string("tuned_run") + seed);
    ASSERT_EQ(cli({"run", path.string(), "--out", out.string(), "--days", "30", "--seed", seed, "-q"}), 0);
    const auto trace = read_trace(out / "trace.csv");
    for (std::size_t k = 10; k < 30; ++k) {
      for (std::size_t j = 0; j < 2; ++j) {
        const std::string suburb = "suburb" + std::to_string(j + 1);
        error_sum[j] += trace.at("error." + suburb).at(k);
        swing_sum[j] += std::abs(trace.at("occupancy." + suburb).at(k) - trace.at("occupancy." + suburb).at(k - 1));
      }
      controlled_failed.push_back(trace.at("metric.failed_parkings").at(k));
    }
    days_counted += 20;
  }
  for (std::size_t j = 0; j < 2; ++j) {
    SCOPED_TRACE("suburb" + std::to_string(j + 1));
    EXPECT_LE(std::abs(error_sum[j] / static_cast<double>(days_counted)), 5.0);
    EXPECT_LE(swing_sum[j] / static_cast<double>(days_counted), 3.0 * floor[j]);
  }
  // The fixed incentive over 2 runs of the same 30 days.
  app::RunSettings settings;
  settings.runs = 2;
  settings.steps = 30;
  settings.seed = 1;
  settings.workers = 2;
  settings.quiet = true;
  const app::Outcome fixed = app::run_experiment(s, path.string(), settings, fresh_directory("tuned_fixed"), "fixed");
  const auto& names = fixed.layout.names();
  const std::size_t failed = static_cast<std::size_t>(std::find(names.begin(), names.end(), "metric.failed_parkings") - names.begin());
  ASSERT_LT(failed, names.size());
  double fixed_failed = 0.0, tuned_failed = 0.0;
  for (std::size_t k = 10; k < 30; ++k) fixed_failed += fixed.stats.mean(k, failed) / 20.0;
  for (double f : controlled_failed) tuned_failed += f / static_cast<double>(controlled_failed.size());
  EXPECT_LT(tuned_failed, fixed_failed);
}

// Within a day, committed feedback and the tuned controllers reach the end-of-morning references with
// the incentive never pinned at a limit (the paper's gains there wound up: incentive at its limit 8 for
// 6-11 periods and 147 / 149 vehicles against references 75 / 105). 4 runs: the end-of-morning
// occupancy varies by ~13 vehicles between runs (the first period's commuters choose at random, as in
// the paper), so the mean of 4 is held within 20 (3 standard errors).
TEST(SumoTuned, WithinDayTracksItsReferencesWithoutWindUp) {
  const fs::path out = fresh_directory("tuned_within_day");
  ASSERT_EQ(cli({"ensemble", test_support::source_path("scenarios/small-within-day.yaml").string(), "--out", out.string(),
                 "--runs", "4", "--seed", "3", "-q"}),
            0);
  std::ifstream in(out / "stats.csv");
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::vector<std::array<double, 4>>> stats;  // signal -> per step (mean, std, min, max)
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string step, signal, v[4];
    std::getline(fields, step, ',');
    std::getline(fields, signal, ',');
    for (auto& x : v) std::getline(fields, x, ',');
    stats[signal].push_back({std::stod(v[0]), std::stod(v[1]), std::stod(v[2]), std::stod(v[3])});
  }
  const double reference[] = {75.0, 105.0};
  for (std::size_t j = 0; j < 2; ++j) {
    const std::string suburb = "suburb" + std::to_string(j + 1);
    SCOPED_TRACE(suburb);
    EXPECT_NEAR(stats.at("occupancy." + suburb).back()[0], reference[j], 20.0);
    for (const auto& step : stats.at("incentive." + suburb)) {
      EXPECT_GT(step[2], 0.0);
      EXPECT_LT(step[3], 8.0);
    }
  }
}

// tune --identify probes SUMO around pi* and designs from the sensitivity it measured, which on small
// is close to the logit's (no capacity binds near the references): within 30 %.
// `tune --identify` on a small scenario: the sensitivities J measured from 8 probing days near the logit's
// (30 %: 8 days of 300 commuters), and a stable loop designed from them.
void expect_identified_near_the_logit(const fs::path& scenario, const fs::path& out) {
  ASSERT_EQ(cli({"tune", scenario.string(), "--out", out.string(), "--identify", "8"}), 0);
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  const std::string tuned = text.str();
  EXPECT_NE(tuned.find("identified from 8 probing days in SUMO"), std::string::npos);
  const std::regex sensitivity(R"(J = ([0-9.]+) vehicles per unit \(logit: ([0-9.]+)\))");
  std::size_t found = 0;
  for (auto it = std::sregex_iterator(tuned.begin(), tuned.end(), sensitivity); it != std::sregex_iterator(); ++it) {
    ++found;
    EXPECT_NEAR(std::stod((*it)[1]), std::stod((*it)[2]), 0.3 * std::stod((*it)[2])) << it->str();
  }
  EXPECT_EQ(found, 2U);
  const scenario::Scenario s = scenario::load_scenario(out);  // the network path was re-pointed from /tmp
  EXPECT_TRUE(analysis::analyse_loop(s).loop.stable);
}

TEST(SumoTuned, IdentifyMeasuresThePlantsSensitivity) {
  expect_identified_near_the_logit(test_support::source_path("scenarios/small.yaml"),
                                   fresh_directory("identify") / "small-identified.yaml");
}

// libtraci (subscriptions for what the plant reads each step, src/sumo/traffic_api.inc) gives the same
// days as libsumo: the same stats.csv, to the byte, for two days of small through `--connect` to a sumo
// server on loopback.
TEST(SumoTransport, LibtraciWithSubscriptionsGivesWhatLibsumoGives) {
  const fs::path dir = fresh_directory("traci");
  const std::string scenario = test_support::source_path("scenarios/small.yaml").string();
  ASSERT_EQ(cli({"run", scenario, "--out", (dir / "libsumo").string(), "--days", "2", "--seed", "4", "-q"}), 0);
  // A free port on loopback, for the server to take.
  const int probe = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  ASSERT_EQ(::bind(probe, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::getsockname(probe, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const int port = ntohs(address.sin_port);
  ::close(probe);
  const std::string server = "sumo -n " + test_support::source_path("networks/small/small.net.xml").string() +
                             " --remote-port " + std::to_string(port) + " >/dev/null 2>&1 &";
  ASSERT_EQ(std::system(server.c_str()), 0);
  ASSERT_EQ(cli({"run", scenario, "--out", (dir / "libtraci").string(), "--days", "2", "--seed", "4", "-q",
                 "--connect", "127.0.0.1:" + std::to_string(port)}),
            0);
  const auto text = [](const fs::path& file) {
    std::ifstream in(file);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
  };
  const std::string libsumo = text(dir / "libsumo" / "stats.csv");
  EXPECT_FALSE(libsumo.empty());
  EXPECT_EQ(text(dir / "libtraci" / "stats.csv"), libsumo);
}

TEST(SumoTuned, IdentifyMeasuresTheMesoPlantsSensitivity) {
  const fs::path dir = fresh_directory("identify_meso");
  const fs::path out = dir / "small-meso-identified.yaml";
  expect_identified_near_the_logit(meso_small(dir), out);
  EXPECT_EQ(scenario::load_scenario(out).sumo->model, sumo::TrafficModel::meso);  // the tuned file keeps it
}

}  // namespace
}  // namespace ergopark

namespace ergopark {
namespace {

// A capacity event closes half of every CBD area from day 1: with no incentives the CBD fills, and SUMO
// then parks at most half the City's 150 spaces; the rewritten file is kept with the day's outputs.
TEST(SumoEvents, CapacityEventsRewriteTheParkingAreasFromTheirDayOn) {
  const fs::path dir = fresh_directory("capacity_event");
  fs::create_directories(dir);
  std::ifstream in(test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string scenario = text.str();
  const std::string network = "  network: ../networks/small\n";
  scenario.replace(scenario.find(network), network.size(),
                   "  network: " + test_support::source_path("networks/small").string() + "\n");
  scenario += "events:\n  - {step: 1, capacity: {city: 0.5}}\n";
  std::ofstream(dir / "capacity.yaml") << scenario;
  ASSERT_EQ(cli({"run", (dir / "capacity.yaml").string(), "--out", (dir / "out").string(), "--days", "2", "--seed", "3",
                 "--policy", "none", "-q"}),
            0);
  const auto trace = read_trace(dir / "out" / "trace.csv");
  EXPECT_GT(trace.at("occupancy.city").at(0), 6.0 * 12.0);  // day 0 (random initial choices) parks more
  EXPECT_LE(trace.at("occupancy.city").at(1), 6.0 * 12.0);  // 6 areas of floor(0.5 x 25) = 12 spaces
  EXPECT_GT(trace.at("metric.failed_parkings").at(1), trace.at("metric.failed_parkings").at(0));
  const fs::path rewritten = dir / "out" / "sumo" / "run0" / "day1" / "parking-from-day1.add.xml";
  ASSERT_TRUE(fs::exists(rewritten));
  std::ifstream file(rewritten);
  std::stringstream xml;
  xml << file.rdbuf();
  EXPECT_NE(xml.str().find(R"(id="pa_cbd_0" lane="cA0_cA1_0" startPos="10.00" endPos="173.20" roadsideCapacity="12")"),
            std::string::npos);
  EXPECT_NE(xml.str().find(R"(roadsideCapacity="250")"), std::string::npos);  // suburbs as they were
}

}  // namespace
}  // namespace ergopark

namespace ergopark {
namespace {

// metric.depart_delay_min is SUMO's own insertion delay: with every commuter of small.yaml starting on one
// one-lane home edge within 10 minutes (1800/h against the ~1400/h a lane inserts), they queue at home,
// and the metric equals the mean departDelay of the commuters in SUMO's tripinfo output (all are inserted
// by the day's end; the statistic output's mean would include the buses).
TEST(SumoMetrics, DepartDelayIsSumosInsertionDelay) {
  const fs::path dir = fresh_directory("depart_delay");
  fs::create_directories(dir / "networks");
  fs::copy(test_support::source_path("networks/small"), dir / "networks" / "small", fs::copy_options::recursive);
  fs::copy(test_support::source_path("networks/vtypes.add.xml"), dir / "networks" / "vtypes.add.xml");
  const fs::path layout_file = dir / "networks" / "small" / "layout.json";
  nlohmann::json layout = nlohmann::json::parse(std::ifstream(layout_file));
  layout["origins"] = {"hxc_hxb"};
  std::ofstream(layout_file) << layout.dump(1);
  std::ifstream in(test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string scenario = text.str();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"  peak_duration_s: 3600\n", "  peak_duration_s: 600\n"},
                                 {"  profile: triangular\n", "  profile: uniform\n"}})
    scenario.replace(scenario.find(from), from.size(), to);
  fs::create_directories(dir / "scenarios");  // small.yaml names ../networks/small
  std::ofstream(dir / "scenarios" / "saturated.yaml") << scenario;
  ASSERT_EQ(cli({"run", (dir / "scenarios" / "saturated.yaml").string(), "--out", (dir / "out").string(), "--days", "1", "-q"}), 0);
  const double metric_min = read_trace(dir / "out" / "trace.csv").at("metric.depart_delay_min").at(0);
  std::ifstream tripinfo(dir / "out" / "sumo" / "run0" / "day0" / "tripinfo.xml");
  std::stringstream xml;
  xml << tripinfo.rdbuf();
  const std::string trips = xml.str();
  const std::regex commuter(R"re(<tripinfo id="commuter[0-9]+"[^>]* departDelay="([0-9.]+)")re");
  double sum_s = 0.0;
  std::size_t count = 0;
  for (std::sregex_iterator it(trips.begin(), trips.end(), commuter), end; it != end; ++it, ++count)
    sum_s += std::stod((*it)[1].str());
  ASSERT_EQ(count, 300u);  // every commuter was inserted (so none waited all day)
  EXPECT_GT(sum_s / 300.0, 30.0);  // the queue is real
  EXPECT_NEAR(metric_min * 60.0, sum_s / 300.0, 0.01);  // tripinfo prints two decimals
}

}  // namespace
}  // namespace ergopark
