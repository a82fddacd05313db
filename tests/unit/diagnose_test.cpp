// `ergopark diagnose` as a command (app/diagnose_command.hpp): the same seed gives the same diagnose.json for any
// number of threads, and bad arguments fail before anything is written. Its verdicts on the paper's
// herding gains and on gentle ones are checked through the binary (tests/cli/CMakeLists.txt).
#include "app/diagnose_command.hpp"
#include "scenario/input_error.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using ergopark::app::command_diagnose;
using ergopark::app::DiagnoseArgs;
using ergopark::test_support::source_path;

fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("ergopark_diagnose_test_" + std::to_string(::getpid())) / name;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A reduced diagnosis of the paper: 40 runs (batches of 16, 16 and 8, which finish out of order on
// several threads) x 60 steps, and a long run of 1100 steps.
DiagnoseArgs small_paper(const fs::path& out, std::size_t threads) {
  DiagnoseArgs a;
  a.scenario = source_path("scenarios/paper.yaml").string();
  a.out = out.string();
  a.runs = 40;
  a.steps = 60;
  a.long_steps = 1100;
  a.seed = 9;
  a.threads = threads;
  a.quiet = true;
  return a;
}

TEST(Diagnose, SameFileForAnyNumberOfThreads) {
  ASSERT_EQ(command_diagnose(small_paper(scratch("1"), 1)), 0);
  const std::string one = read(scratch("1") / "diagnose.json");
  EXPECT_NE(one.find("\"verdict\""), std::string::npos);
  for (std::size_t threads : {2U, 3U}) {
    const fs::path out = scratch(std::to_string(threads));
    ASSERT_EQ(command_diagnose(small_paper(out, threads)), 0);
    EXPECT_EQ(read(out / "diagnose.json"), one) << threads << " threads";
  }
  fs::remove_all(scratch(""));
}

TEST(Diagnose, BadArgumentsFailBeforeAnythingIsWritten) {
  const fs::path out = scratch("bad");
  DiagnoseArgs a = small_paper(out, 1);
  a.runs = 1;  // no spread across runs to measure
  EXPECT_THROW(command_diagnose(a), ergopark::scenario::InputError);
  a = small_paper(out, 1);
  a.long_steps = 1000;  // less than --steps + 1000 after the burn-in
  EXPECT_THROW(command_diagnose(a), ergopark::scenario::InputError);
  a = small_paper(out, 1);
  a.scenario = source_path("scenarios/small.yaml").string();  // SUMO: refused
  EXPECT_THROW(command_diagnose(a), ergopark::scenario::InputError);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
