// `compare` and a fixed-seed regression on networks/small, through the CLI entry point in-process
// (label "sumo"; ctest runs each case in its own process, as libsumo needs).
//
// To regenerate tests/sumo/small_expected.json after a deliberate change of the plant, the network or
// the random streams: ERGOPARK_UPDATE_EXPECTED=1 ctest --preset release -R SumoRegression, then review
// and commit the diff.
#include "app/commands.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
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
  const fs::path dir = fs::temp_directory_path() / ("ergopark_sumo_cli_" + name);
  fs::remove_all(dir);
  return dir;
}

// policy -> signal -> mean, from comparison.csv.
std::map<std::string, std::map<std::string, double>> read_comparison(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "policy,metric,mean,std");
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

TEST(SumoCompare, IncentivesMoveCommutersOutOfTheCbd) {
  const fs::path out = fresh_directory("compare");
  ASSERT_EQ(cli({"compare", test_support::source_path("scenarios/small.yaml").string(), "--out", out.string(),
                 "--runs", "1", "--days", "6", "--seed", "2", "-q"}),
            0);
  const auto table = read_comparison(out / "comparison.csv");
  ASSERT_TRUE(table.count("none") && table.count("controlled") && table.count("fixed"));
  EXPECT_EQ(table.at("none").at("incentive.suburb1"), 0.0);
  EXPECT_LT(table.at("controlled").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("occupancy.city"), table.at("none").at("occupancy.city"));
  EXPECT_LT(table.at("fixed").at("metric.search_time_h"), table.at("none").at("metric.search_time_h"));
  EXPECT_TRUE(fs::exists(out / "comparison.md"));
  for (const char* policy : {"none", "controlled", "fixed"}) EXPECT_TRUE(fs::exists(out / policy / "stats.csv"));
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

}  // namespace
}  // namespace ergopark
