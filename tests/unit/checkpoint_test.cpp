// A checkpoint is read back only if it is what ergopark wrote: hand-edited or truncated ones are refused
// (exit 2: an InputError) naming the key, before anything runs (issue 26, class 7).
#include "app/checkpoint.hpp"
#include "app/experiment.hpp"
#include "app/inputs.hpp"
#include "loop/ensemble.hpp"
#include "scenario/input_error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace ergopark::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(test_support::source_path("scenarios/paper.yaml"), scenario_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A checkpoint as ensemble writes it after `batches` batches (each step's signals all 1.0 in every run).
  json written(std::size_t batches) const {
    const scenario::Scenario s = scenario::load_scenario(scenario_);
    RunSettings settings;
    settings.runs = 2 * loop::kRunsPerBatch;
    settings.steps = 3;
    settings.seed = 7;
    settings.threads = settings.workers = 1;
    const std::size_t signals = s.signal_layout().size();
    loop::StepStatistics stats(settings.steps, signals);
    const std::vector<double> row(signals, 1.0);
    for (std::size_t r = 0; r < batches * loop::kRunsPerBatch; ++r)
      for (std::size_t k = 0; k < settings.steps; ++k) stats.add(k, row);
    write_checkpoint(scenario_.string(), s, "controlled", settings, input_fingerprints(s, scenario_), batches, stats, dir_);
    std::ifstream in(dir_ / "checkpoint.json");
    return json::parse(in);
  }

  // The message of the InputError read_checkpoint throws for j, or "" if it reads.
  std::string refusal(const json& j) const {
    try {
      read_checkpoint(j.dump(), dir_ / "checkpoint.json");
    } catch (const scenario::InputError& e) {
      return e.what();
    }
    return "";
  }

  // One folder per test: ctest runs them side by side.
  fs::path dir_ = fs::current_path() / (std::string("checkpoint_test_") +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::path scenario_ = dir_ / "paper.yaml";
};

TEST_F(CheckpointTest, ReadsWhatEnsembleWrote) {
  EXPECT_EQ(refusal(written(0)), "");
  const Resumption r = read_checkpoint(written(1).dump(), dir_ / "checkpoint.json");
  EXPECT_EQ(r.batches, 1U);
  ASSERT_TRUE(r.stats.has_value());
  EXPECT_EQ(r.stats->count(2), loop::kRunsPerBatch);
}

TEST_F(CheckpointTest, RefusesInputsEmptiedOrOfAnotherScenario) {
  json j = written(0);
  j["inputs"] = json::object();

  EXPECT_NE(refusal(j).find("inputs"), std::string::npos);
  EXPECT_NE(refusal(j).find("not recorded"), std::string::npos);

  const fs::path other = dir_ / "other.yaml";
  fs::copy_file(scenario_, other);
  j = written(0);
  j["scenario_path"] = other.string();
  EXPECT_NE(refusal(j).find("recorded but not read"), std::string::npos) << refusal(j);
}

TEST_F(CheckpointTest, RefusesAScenarioTextThatIsNotTheFile) {
  json j = written(0);
  j["scenario_text"] = j["scenario_text"].get<std::string>() + "# edited\n";
  EXPECT_NE(refusal(j).find("scenario_text: differs from"), std::string::npos) << refusal(j);
}

TEST_F(CheckpointTest, RefusesStatisticsThatAreNotTheMergedRuns) {
  const json good = written(1);
  json j = good;
  j["statistics"][0] = -1.0;  // a count below zero
  EXPECT_NE(refusal(j).find("statistics"), std::string::npos) << refusal(j);
  j = good;
  j["statistics"][1] = 1.0e12;  // a count far above the runs merged
  EXPECT_NE(refusal(j).find("step 1 counts"), std::string::npos) << refusal(j);
  j = good;
  j["statistics"].erase(j["statistics"].size() - 1);  // cut short
  EXPECT_NE(refusal(j).find("statistics: expected the table of 3 steps"), std::string::npos) << refusal(j);
  j = good;
  j["batches_merged"] = 2;  // says more than the table holds
  EXPECT_NE(refusal(j).find("counts 16 runs where batches_merged makes 32"), std::string::npos) << refusal(j);
}

TEST_F(CheckpointTest, RefusesWhatIsNotACheckpoint) {
  EXPECT_NE(refusal(json::array({1, 2})).find("expected a JSON object"), std::string::npos);
  try {
    read_checkpoint("{\"inputs\": ", dir_ / "checkpoint.json");
    FAIL() << "a truncated checkpoint was read";
  } catch (const scenario::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not JSON at byte"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ergopark::app
