// The files ergopark writes (app/output.hpp).
#include "app/output.hpp"
#include "io/atomic_write.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <unistd.h>
#include <vector>

namespace {

using ergopark::app::stats_csv;
using ergopark::app::summarise;
using ergopark::loop::SignalLayout;
using ergopark::loop::StepStatistics;

SignalLayout one_suburb() { return SignalLayout({"s"}, "c", {"k"}, {}); }  // 1 + 1 + 2 + 2 + 1 = 7 signals

TEST(Output, StatsCsvLongForm) {
  const SignalLayout layout = one_suburb();
  StepStatistics stats(2, layout.size());
  stats.add(0, std::vector<double>{1, 2, 3, 4, 5, 6, 7});
  stats.add(0, std::vector<double>{3, 2, 3, 4, 5, 6, 7});
  stats.add(1, std::vector<double>{0.5, 0, 0, 0, 0, 0, 0});
  stats.add(1, std::vector<double>{0.5, 0, 0, 0, 0, 0, 0});
  const std::string csv = stats_csv(layout, stats);
  std::istringstream in(csv);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 1U + 2U * 7U);
  EXPECT_EQ(lines[0], "step,signal,mean,std,min,max");
  // mean 2, sample std sqrt(2), min 1, max 3.
  EXPECT_EQ(lines[1].rfind("0,incentive.s,2,1.414213562373", 0), 0U) << lines[1];
  EXPECT_EQ(lines[1].substr(lines[1].size() - 4), ",1,3");
  EXPECT_EQ(lines[2], "0,error.s,2,0,2,2");
  EXPECT_EQ(lines[8], "1,incentive.s,0.5,0,0.5,0.5");
  EXPECT_EQ(lines[13].rfind("1,choices.k.c,", 0), 0U);
  EXPECT_EQ(lines[14].rfind("1,swing.s,", 0), 0U);
}

// A file of many pieces: each piece ends a line, and the file written is the string.
TEST(Output, StatsCsvComesInPiecesOfWholeLines) {
  const SignalLayout layout = one_suburb();
  StepStatistics stats(3000, layout.size());
  for (std::size_t k = 0; k < stats.steps(); ++k)
    for (std::size_t r = 0; r < 2; ++r) stats.add(k, std::vector<double>(layout.size(), 1.0 / (3.0 + static_cast<double>(k + r))));
  std::vector<std::string> pieces;
  ergopark::app::format_stats_csv(layout, stats, [&pieces](std::string_view piece) { pieces.emplace_back(piece); });
  ASSERT_GT(pieces.size(), 4U);
  std::string joined;
  for (const auto& piece : pieces) {
    ASSERT_FALSE(piece.empty());
    EXPECT_EQ(piece.back(), '\n');
    joined += piece;
  }
  const std::string csv = stats_csv(layout, stats);
  EXPECT_EQ(joined, csv);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), 1U + 3000U * layout.size());

  const auto dir = std::filesystem::temp_directory_path() / ("ergopark_output_pieces_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ergopark::app::write_stats_csv(dir / "stats.csv", layout, stats);
  std::ifstream in(dir / "stats.csv");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), csv);
  std::filesystem::remove_all(dir);
}

// runs.csv: one line per policy, run and column, every value exact (shortest round trip), in pieces of
// whole lines as stats.csv; the file is the string.
TEST(Output, RunsCsvIsExactAndComesInPiecesOfWholeLines) {
  StepStatistics a(1, 1), b(1, 1);
  for (std::size_t r = 0; r < 3000; ++r) a.add_run(r, std::vector<double>{0.1 * static_cast<double>(r), 1.0 / 3.0});
  b.add_run(0, std::vector<double>{-2.5, 1e-300});
  const std::vector<std::string> columns{"occupancy.s", "square_error.s"};
  const std::vector<ergopark::app::RunRows> rows{{"none", &a}, {"fixed", &b}};
  std::vector<std::string> pieces;
  ergopark::app::format_runs_csv(columns, rows, [&pieces](std::string_view piece) { pieces.emplace_back(piece); });
  ASSERT_GT(pieces.size(), 1U);
  std::string joined;
  for (const auto& piece : pieces) {
    EXPECT_EQ(piece.back(), '\n');
    joined += piece;
  }
  const std::string csv = ergopark::app::runs_csv(columns, rows);
  EXPECT_EQ(joined, csv);
  EXPECT_EQ(csv.rfind("policy,run,signal,value\nnone,0,occupancy.s,0\nnone,0,square_error.s,0.3333333333333333\n", 0), 0U);
  EXPECT_NE(csv.find("\nfixed,0,occupancy.s,-2.5\nfixed,0,square_error.s,1e-300\n"), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), 1U + 2U * 3001U);
  const auto dir = std::filesystem::temp_directory_path() / ("ergopark_output_runs_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ergopark::app::write_runs_csv(dir / "runs.csv", columns, rows);
  std::ifstream in(dir / "runs.csv");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), csv);
  std::filesystem::remove_all(dir);
}

TEST(Output, SummaryAveragesTheSecondHalfOfTheSteps) {
  const SignalLayout layout = one_suburb();
  StepStatistics stats(5, layout.size());  // steps 2, 3, 4 are summarised
  for (std::size_t k = 0; k < 5; ++k) {
    const double v = static_cast<double>(k * k);
    stats.add(k, std::vector<double>{v, -v, 1, 1, 1, 1, 0});
    stats.add(k, std::vector<double>{v + 2.0, -v, 1, 1, 1, 1, 0});
  }
  const auto summary = summarise(layout, stats);
  ASSERT_EQ(summary.size(), layout.size());
  EXPECT_EQ(summary[0].name, "incentive.s");
  // Per-step means k^2 + 1 at k = 2, 3, 4: (5 + 10 + 17) / 3; per-step std sqrt(2) everywhere.
  EXPECT_DOUBLE_EQ(summary[0].mean, 32.0 / 3.0);
  EXPECT_DOUBLE_EQ(summary[0].std, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(summary[1].mean, -(4.0 + 9.0 + 16.0) / 3.0);
  EXPECT_EQ(summary[1].std, 0.0);
}

TEST(Output, WriteAtomicallyReplacesTheFileAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("ergopark_output_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto path = dir / "out.txt";
  ergopark::io::write_atomically(path, "first\n");
  ergopark::io::write_atomically(path, "second\n");
  std::ifstream in(path);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "second\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1U);
  EXPECT_ANY_THROW(ergopark::io::write_atomically(dir / "missing" / "x.txt", "x"));
  std::filesystem::remove_all(dir);
}

// A file abandoned before commit() (an exception while it was being written) leaves the target as it
// was and no temporary.
TEST(Output, AtomicFileWithoutCommitLeavesTheTargetAsItWas) {
  const auto dir = std::filesystem::temp_directory_path() / ("ergopark_output_abandon_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ergopark::io::write_atomically(dir / "out.txt", "old\n");
  {
    ergopark::io::AtomicFile file(dir / "out.txt");
    file.write("new, ");
    file.write("half written");
  }
  std::ifstream in(dir / "out.txt");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "old\n");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1U);
  std::filesystem::remove_all(dir);
}

// A link planted under the file's name is replaced, never written through (the target stays as it was).
TEST(Output, WriteAtomicallyDoesNotFollowAPlantedSymlink) {
  const auto dir = std::filesystem::temp_directory_path() / ("ergopark_output_link_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "victim.txt") << "keep\n"; }
  std::filesystem::create_symlink(dir / "victim.txt", dir / "out.txt");
  ergopark::io::write_atomically(dir / "out.txt", "written\n");
  std::ifstream victim(dir / "victim.txt"), out(dir / "out.txt");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(victim)), std::istreambuf_iterator<char>()), "keep\n");
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>()), "written\n");
  EXPECT_FALSE(std::filesystem::is_symlink(dir / "out.txt"));
  std::filesystem::remove_all(dir);
}

}  // namespace
