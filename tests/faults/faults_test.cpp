// Faults and interruptions, through the real `ergopark` binary (labels "cli" and "sumo"): SIGINT stops
// a run early, keeps what finished and a checkpoint; --resume ends with the same stats.csv
// as an uninterrupted run; SUMO failures give one line and exit code 1; outputs are never half-written.
#include "loop/ensemble.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <thread>

extern char** environ;

namespace ergopark {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

fs::path fresh(const std::string& name) {
  const fs::path dir = test_support::scratch_path("ergopark_faults_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Process {
  pid_t pid = -1;
  fs::path stderr_file, stdout_file;
};

// Starts ergopark with args (under `launcher`, e.g. mpiexec and its options, if given), its stderr to a
// file (and its stdout, with keep_stdout; else to /dev/null); with own_group in a process group of its
// own (its id the pid), as a shell starts a job.
Process start(const std::vector<std::string>& args, const std::string& name, const std::vector<std::string>& launcher = {},
              bool own_group = false, bool keep_stdout = false) {
  Process p;
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  if (own_group) {
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
  }
  p.stderr_file = test_support::scratch_path("ergopark_faults_" + name + ".stderr");
  p.stdout_file = keep_stdout ? test_support::scratch_path("ergopark_faults_" + name + ".stdout") : fs::path("/dev/null");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, p.stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, p.stdout_file.c_str(),
                                   keep_stdout ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY, 0644);
  std::vector<std::string> argv_text = launcher;
  argv_text.push_back(ERGOPARK_BINARY);
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  EXPECT_EQ(posix_spawn(&p.pid, argv[0], &actions, &attributes, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return p;
}

int wait_exit(const Process& p) {
  int status = 0;
  waitpid(p.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Whether pid, a child of this process not waited for yet, still runs (one that ended is a zombie).
bool running(pid_t pid) {
  const std::string stat = read(fs::path("/proc") / std::to_string(pid) / "stat");
  const std::size_t state = stat.rfind(')');
  return state != std::string::npos && stat.compare(state, 3, ") Z") != 0;
}

// Hang guards, not speed tests: how long a wait may take before the test gives up on it. Far above
// what anything here needs on a slow, busy machine.
constexpr auto kHangGuard = std::chrono::minutes(3);

// Waits for p's exit as wait_exit does, but ends it (SIGKILL) and fails, rather than hang, if it is
// still running after `limit`.
int wait_exit_within(const Process& p, std::chrono::seconds limit = kHangGuard) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (running(p.pid) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(10ms);
  if (running(p.pid)) {
    ADD_FAILURE() << "still running after " << limit.count() << " s (hung?), killed: " << read(p.stderr_file);
    kill(p.pid, SIGKILL);
  }
  return wait_exit(p);
}

// Polls `ready` until it holds; fails, saying which, if p ends first or (a hang guard) `limit` passes.
::testing::AssertionResult wait_until(const Process& p, const std::function<bool()>& ready, const std::string& what,
                                      std::chrono::seconds limit = kHangGuard) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  for (;;) {
    if (ready()) return ::testing::AssertionSuccess();
    if (!running(p.pid))
      return ready() ? ::testing::AssertionSuccess()
                     : ::testing::AssertionFailure() << "the process ended before " << what << ": " << read(p.stderr_file);
    if (std::chrono::steady_clock::now() > deadline)
      return ::testing::AssertionFailure() << "no " << what << " after " << limit.count() << " s: " << read(p.stderr_file);
    std::this_thread::sleep_for(10ms);
  }
}

int run(const std::vector<std::string>& args, const std::string& name = "run", const std::vector<std::string>& launcher = {}) {
  return wait_exit(start(args, name, launcher));
}

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
  return false;
}

// batches_merged of DIR/checkpoint.json; 0 while there is none (or it is being removed by a run that
// finished).
std::size_t checkpointed_batches(const fs::path& dir) {
  const nlohmann::json j = nlohmann::json::parse(read(dir / "checkpoint.json"), nullptr, false);
  return j.is_object() && j.contains("batches_merged") ? j.at("batches_merged").get<std::size_t>() : 0;
}

// The batches of an abstract ensemble of `runs` (a SUMO batch is one run).
std::size_t abstract_batches(std::size_t runs) { return (runs + loop::kRunsPerBatch - 1) / loop::kRunsPerBatch; }

// At most three quarters of an abstract ensemble's `batches`: a checkpoint holding no more than that
// leaves a quarter to run, at least a third of what ran before it (an abstract run writes its first
// checkpoint a second in), far longer than a signal takes to arrive.
std::size_t abstract_stop_point(std::size_t batches) { return 3 * batches / 4; }

// Waits until the checkpoint in dir holds a finished batch: the state in which to stop a run that is to
// keep what finished. It also checks that at most `at_most` batches are in it, chosen by the caller so
// that a stop sent then finds work left; a first checkpoint holding more says the run is too short for
// this machine (make it longer), not that the code is wrong.
::testing::AssertionResult wait_for_checkpoint(const Process& p, const fs::path& dir,
                                               std::size_t at_most = std::numeric_limits<std::size_t>::max()) {
  std::size_t seen = 0;
  const auto found = wait_until(p, [&] { return (seen = checkpointed_batches(dir)) > 0; },
                                "checkpoint with a finished batch in " + dir.string());
  if (!found) return found;
  if (seen > at_most)
    return ::testing::AssertionFailure() << "the first checkpoint seen in " << dir << " holds " << seen << " batches, more than "
                                         << at_most << ": too little left to interrupt; the run is too short for this machine";
  return ::testing::AssertionSuccess();
}

// Interrupts `args` (an ensemble of `batches`) once its checkpoint holds a finished batch and at most
// `at_most`, checks the stop left that checkpoint (and no temporaries), resumes, and compares with an
// uninterrupted run of the same arguments in one process. The interrupted run also gets `cut_only` (one
// thread, say, so that how long it runs does not depend on the number of cores; results do not depend
// on it); it and the resumption run under `launcher`, if given.
void interrupt_and_resume(const std::vector<std::string>& args, std::size_t batches, std::size_t at_most, const std::string& name,
                          const std::vector<std::string>& cut_only = {}, const std::vector<std::string>& launcher = {}) {
  const fs::path whole = fresh(name + "_whole"), cut = fresh(name + "_cut");
  std::vector<std::string> a = args;
  a.insert(a.end(), {"--out", whole.string()});
  ASSERT_EQ(run(a), 0);

  std::vector<std::string> b = args;
  b.insert(b.end(), cut_only.begin(), cut_only.end());
  b.insert(b.end(), {"--out", cut.string()});
  const Process p = start(b, name, launcher);
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, cut, at_most);
  const auto signalled = std::chrono::steady_clock::now();
  kill(p.pid, SIGINT);
  const int code = wait_exit_within(p);
  const auto stop_time = std::chrono::steady_clock::now() - signalled;
  ASSERT_TRUE(ready);
  // mpirun itself ends with 1 after it was signalled, whatever its ranks' exit codes (130 here).
  if (launcher.empty()) ASSERT_EQ(code, 130) << read(p.stderr_file);
  else ASSERT_NE(code, 0) << read(p.stderr_file);
  // How quickly it stopped is for the log, not a test (machines are noisy); that it stopped early
  // shows in the checkpoint.
  ::testing::Test::RecordProperty("stop_ms", static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(stop_time).count()));
  ASSERT_TRUE(fs::exists(cut / "checkpoint.json"));
  EXPECT_GT(checkpointed_batches(cut), 0U);
  EXPECT_LT(checkpointed_batches(cut), batches) << "the stop came after the last batch";
  EXPECT_FALSE(has_temporaries(cut));
  EXPECT_NE(read(p.stderr_file).find("--resume"), std::string::npos);

  ASSERT_EQ(run({"ensemble", "--resume", cut.string(), "-q"}, "resume", launcher), 0) << read(test_support::scratch_path("ergopark_faults_resume.stderr"));
  EXPECT_FALSE(fs::exists(cut / "checkpoint.json"));
  EXPECT_EQ(read(cut / "stats.csv"), read(whole / "stats.csv"));
}

// The checkpoint is written as batches merge: a SIGKILL, which nothing can catch, loses only the runs in
// progress, and the resumption ends where an uninterrupted run does. Abstract checkpoints are written once
// a second, the first a second in; the killed run has one thread, whose 20000 runs take several
// seconds (4 here) on any number of cores.
TEST(Interrupt, SigkillKeepsTheCheckpointOfWhatFinished) {
  const std::vector<std::string> args{"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--runs",
                                      "20000", "--steps", "1000", "--seed", "5", "-q", "--out"};
  const fs::path whole = fresh("sigkill_whole"), cut = fresh("sigkill_cut");
  std::vector<std::string> a = args, b = args;
  a.push_back(whole.string());
  b.insert(b.end() - 1, {"--threads", "1"});
  b.push_back(cut.string());
  ASSERT_EQ(run(a), 0);
  const Process p = start(b, "sigkill");
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, cut, abstract_stop_point(abstract_batches(20000)));
  kill(p.pid, SIGKILL);
  wait_exit(p);
  ASSERT_TRUE(ready);
  const std::size_t kept = checkpointed_batches(cut);
  ASSERT_GT(kept, 0U) << "the killed run left no checkpoint of what finished";
  EXPECT_LT(kept, abstract_batches(20000));
  ASSERT_EQ(run({"ensemble", "--resume", cut.string(), "-q"}, "sigkill_resume"), 0)
      << read(test_support::scratch_path("ergopark_faults_sigkill_resume.stderr"));
  EXPECT_EQ(read(cut / "stats.csv"), read(whole / "stats.csv"));
}

// Signals repeated while the stop is under way (timeout, an impatient Ctrl-C, to the whole process
// group) change nothing: exit 130, the finished results and the checkpoint.
TEST(Interrupt, RepeatedSignalsToTheProcessGroupKeepWhatFinished) {
  const fs::path cut = fresh("repeated");
  const Process p = start({"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--runs", "100000000",
                           "--steps", "100", "-q", "--out", cut.string()},
                          "repeated", {}, true);
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, cut);
  for (int i = 0; i < 20; ++i) {
    kill(-p.pid, i % 2 == 0 ? SIGINT : SIGTERM);
    std::this_thread::sleep_for(1ms);
  }
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(ready);
  EXPECT_GT(checkpointed_batches(cut), 0U);
  EXPECT_NE(read(cut / "summary.json").find("\"complete\": false"), std::string::npos);
  EXPECT_FALSE(has_temporaries(cut));
}

// Interrupts `args` (with --out dir) once its checkpoint holds a finished batch; expects exit 130.
void interrupt_after_a_batch(std::vector<std::string> args, const fs::path& dir, const std::string& name) {
  args.insert(args.end(), {"--out", dir.string()});
  const Process p = start(args, name);
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, dir);
  kill(p.pid, SIGINT);
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(ready);
}

// A resume checks the fingerprints of what the interrupted run read (here the scenario file, by its
// absolute path, so resuming from elsewhere finds it) and refuses a changed input by name.
TEST(Interrupt, ResumeRefusesAChangedScenarioFile) {
  const fs::path dir = fresh("changed_scenario");
  fs::create_directories(dir);
  fs::copy(test_support::source_path("scenarios/paper.yaml"), dir / "paper.yaml");
  ASSERT_NO_FATAL_FAILURE(interrupt_after_a_batch(
      {"ensemble", (dir / "paper.yaml").string(), "--runs", "100000000", "--steps", "100", "-q"}, dir / "out", "changed"));
  const nlohmann::json checkpoint = nlohmann::json::parse(read(dir / "out/checkpoint.json"));
  EXPECT_TRUE(checkpoint.at("inputs").contains((dir / "paper.yaml").string())) << checkpoint.at("inputs").dump();
  std::ofstream(dir / "paper.yaml", std::ios::app) << "# edited\n";
  const Process p = start({"ensemble", "--resume", (dir / "out").string(), "-q"}, "changed_resume");
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("paper.yaml: changed since the interrupted run"), std::string::npos)
      << read(p.stderr_file);
}

// --resume takes its settings from the checkpoint; others given with it are refused, not ignored.
TEST(Interrupt, ResumeRefusesOtherSettings) {
  const fs::path dir = fresh("resume_args");
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--runs", "5"}, {"--seed", "3"}, {test_support::source_path("scenarios/paper.yaml").string()},
        {"--gui"}, {"--sumo-option=--eager-insert"}}) {
    std::vector<std::string> args{"ensemble", "--resume", dir.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const Process p = start(args, "resume_args");
    EXPECT_EQ(wait_exit(p), 2) << extra.front();
    EXPECT_NE(read(p.stderr_file).find("--resume: the checkpoint fixes scenario and settings"), std::string::npos)
        << read(p.stderr_file);
  }
}

// An interrupted compare names `compare --resume DIR`, which finishes every policy and writes the same
// comparison as an uninterrupted compare, leaving no checkpoint behind. It is stopped in its first
// policy, once that has checkpointed some batches with a quarter still to run (20000 runs a policy on
// one thread take seconds, 4 here: several times the second before an abstract run's first checkpoint).
TEST(Interrupt, CompareResumesToTheSameComparison) {
  const std::vector<std::string> args{"compare", test_support::source_path("scenarios/paper.yaml").string(), "--runs",
                                      "20000", "--steps", "1000", "--seed", "6", "-q", "--out"};
  const fs::path whole = fresh("compare_whole"), cut = fresh("compare_cut");
  std::vector<std::string> a = args, b = args;
  a.push_back(whole.string());
  b.insert(b.end() - 1, {"--threads", "1"});
  b.push_back(cut.string());
  ASSERT_EQ(run(a), 0);
  const Process p = start(b, "compare_cut");
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, cut / "none", abstract_stop_point(abstract_batches(20000)));
  kill(p.pid, SIGINT);
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(ready);
  EXPECT_GT(checkpointed_batches(cut / "none"), 0U);
  EXPECT_LT(checkpointed_batches(cut / "none"), abstract_batches(20000)) << "the stop came after the policy's last batch";
  EXPECT_NE(read(p.stderr_file).find("ergopark compare --resume " + cut.string()), std::string::npos) << read(p.stderr_file);
  ASSERT_EQ(run({"compare", "--resume", cut.string(), "-q"}, "compare_resume"), 0)
      << read(test_support::scratch_path("ergopark_faults_compare_resume.stderr"));
  EXPECT_EQ(read(cut / "comparison.csv"), read(whole / "comparison.csv"));
  EXPECT_EQ(read(cut / "controlled/stats.csv"), read(whole / "controlled/stats.csv"));
  EXPECT_FALSE(fs::exists(cut / "none/checkpoint.json"));
  EXPECT_FALSE(fs::exists(cut / "controlled/checkpoint.json"));
  EXPECT_FALSE(fs::exists(cut / "compare.json"));
}

// compare --precision runs in rounds of whole batches, run r keeping its seed: its result is the fixed
// compare of the size it ended at, byte for byte; interrupted in a later round, its resumption decides
// as the uninterrupted study did. 16 runs first, then (0.001 % is out of reach) straight to --max-runs.
TEST(Interrupt, PrecisionRoundsGiveTheFixedCompareOfTheirSizeAndResume) {
  const std::string paper = test_support::source_path("scenarios/paper.yaml").string();
  const std::vector<std::string> args{"compare", paper, "--precision", "0.001%", "--runs", "16", "--max-runs", "12000",
                                      "--steps", "1000", "--seed", "8", "-q", "--out"};
  const fs::path whole = fresh("precision_whole"), cut = fresh("precision_cut"), fixed = fresh("precision_fixed");
  std::vector<std::string> a = args, b = args;
  a.push_back(whole.string());
  b.insert(b.end() - 1, {"--threads", "1"});  // a round's length then does not depend on the number of cores
  b.push_back(cut.string());
  ASSERT_EQ(run(a), 0);
  const nlohmann::json report = nlohmann::json::parse(read(whole / "comparison.json"));
  EXPECT_FALSE(report.at("precision").at("met").get<bool>());
  EXPECT_NE(read(whole / "comparison.md").find("NOT every named interval is that narrow after 12000 runs"), std::string::npos);
  ASSERT_EQ(run({"compare", paper, "--runs", "12000", "--steps", "1000", "--seed", "8", "-q", "--out", fixed.string()}), 0);
  EXPECT_EQ(read(whole / "runs.csv"), read(fixed / "runs.csv"));
  EXPECT_EQ(read(whole / "controlled/stats.csv"), read(fixed / "controlled/stats.csv"));
  EXPECT_EQ(read(whole / "comparison.csv"), read(fixed / "comparison.csv"));

  const Process p = start(b, "precision_cut");
  // Stopped in the second round, once it has begun (it says so): 2 x 11984 runs on one thread are left,
  // seconds of work.
  const ::testing::AssertionResult second_round = wait_until(
      p, [&] { return read(p.stderr_file).find("none: 11984 runs more") != std::string::npos; }, "second round");
  kill(p.pid, SIGINT);
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(second_round);
  ASSERT_EQ(run({"compare", "--resume", cut.string(), "-q"}, "precision_resume"), 0)
      << read(test_support::scratch_path("ergopark_faults_precision_resume.stderr"));
  EXPECT_EQ(read(cut / "comparison.json"), read(whole / "comparison.json"));
  EXPECT_EQ(read(cut / "runs.csv"), read(whole / "runs.csv"));
  EXPECT_FALSE(fs::exists(cut / "compare.json"));
}

// Stopped on one thread (20000 runs take seconds, 4 here, whatever the number of cores) once it has
// checkpointed (a second in) with a quarter of its batches left.
TEST(Interrupt, AbstractEnsembleResumesToTheSameStatistics) {
  interrupt_and_resume({"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--runs", "20000",
                        "--steps", "1000", "--seed", "4", "-q"},
                       abstract_batches(20000), abstract_stop_point(abstract_batches(20000)), "abstract", {"--threads", "1"});
}

#ifdef ERGOPARK_MPIEXEC
// mpiexec passes the stop on to its ranks; rank 0 writes what finished and the checkpoint, every rank
// ends by itself, and the resumption over 2 ranks starts from wherever that left the batches. A rank
// runs one thread: 40000 runs over 2 take seconds (4 here) on any machine, several times the second
// before rank 0's first checkpoint.
TEST(Interrupt, AbstractEnsembleOverMpiRanksResumesToTheSameStatistics) {
  interrupt_and_resume({"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--runs", "40000",
                        "--steps", "1000", "--seed", "4", "-q"},
                       abstract_batches(40000), abstract_stop_point(abstract_batches(40000)), "mpi", {}, {ERGOPARK_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-n", "2"});
}
#endif

// A SUMO batch is one run: stopped once 1 or 2 of the 4 runs are in the checkpoint. The worker whose run
// completed the merge has just begun another, so a run of 3 days at least is left.
TEST(InterruptSumo, SumoEnsembleResumesToTheSameStatistics) {
  interrupt_and_resume({"ensemble", test_support::source_path("scenarios/small.yaml").string(), "--runs", "4", "--days",
                        "3", "--workers", "2", "--seed", "4", "-q"},
                       4, 2, "sumo");
}

// The pids of pid's children.
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> children;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::istringstream stat(read(e.path() / "stat"));
    std::string pid_text, command, state;
    pid_t ppid = 0;
    // pid (comm) state ppid: ergopark's workers have no ')' or space in their comm
    if (stat >> pid_text >> command >> state >> ppid && ppid == pid) children.push_back(std::stoi(pid_text));
  }
  return children;
}

// Ctrl-C on a terminal signals the whole process group, workers included: the parent stops them and
// exits 130 with a checkpoint of the runs that finished (not "worker process 0 died"). Signalled once
// 1 to 4 of the 6 runs are in the checkpoint: both workers are then in runs of their own (the one whose
// run completed the merge has just begun another).
TEST(InterruptSumo, CtrlCToTheProcessGroupStopsWithACheckpoint) {
  const fs::path cut = fresh("sumo_group");
  const Process p = start({"ensemble", test_support::source_path("scenarios/small.yaml").string(), "--runs", "6", "--days",
                           "3", "--workers", "2", "-q", "--out", cut.string()},
                          "sumo_group", {}, true);
  const ::testing::AssertionResult ready = wait_for_checkpoint(p, cut, 4);
  kill(-p.pid, SIGINT);
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(ready);
  EXPECT_TRUE(fs::exists(cut / "checkpoint.json"));
  EXPECT_GT(checkpointed_batches(cut), 0U) << "the finished runs are kept";
  EXPECT_LT(checkpointed_batches(cut), 6U);
  EXPECT_EQ(read(p.stderr_file).find("died"), std::string::npos) << read(p.stderr_file);
}

// Worker processes die with their parent, even a SIGKILLed one.
TEST(InterruptSumo, WorkersEndWithAKilledParent) {
  const fs::path cut = fresh("sumo_orphans");
  const Process p = start({"ensemble", test_support::source_path("scenarios/small.yaml").string(), "--runs", "6", "--days",
                           "3", "--workers", "2", "-q", "--out", cut.string()},
                          "sumo_orphans");
  std::vector<pid_t> workers;
  for (int i = 0; i < 1000 && workers.size() < 2; ++i) {
    std::this_thread::sleep_for(10ms);
    workers = children_of(p.pid);
  }
  ASSERT_EQ(workers.size(), 2U);
  kill(p.pid, SIGKILL);
  wait_exit(p);
  // A zombie is dead too (a container's init may never reap it).
  const auto alive = [&] {
    return std::any_of(workers.begin(), workers.end(), [](pid_t w) {
      const std::string stat = read(fs::path("/proc") / std::to_string(w) / "stat");
      const std::size_t state = stat.rfind(')');
      return state != std::string::npos && stat.compare(state, 3, ") Z") != 0;
    });
  };
  for (int i = 0; i < 1000 && alive(); ++i) std::this_thread::sleep_for(10ms);
  EXPECT_FALSE(alive()) << "worker processes outlived their parent";
}

TEST(SumoFailure, RejectedNetworkGivesOneLineAndExitCodeOne) {
  // A copy of networks/small whose net file lacks its last lines (every edge is still there, so the
  // scenario validates): SUMO rejects it at start.
  const fs::path dir = fresh("badnet");
  fs::create_directories(dir / "networks");
  fs::copy(test_support::source_path("networks/small"), dir / "networks/small", fs::copy_options::recursive);
  fs::copy(test_support::source_path("networks/vtypes.add.xml"), dir / "networks/vtypes.add.xml");
  const std::string net = read(dir / "networks/small/small.net.xml");
  std::ofstream(dir / "networks/small/small.net.xml", std::ios::trunc) << net.substr(0, net.size() - 200);
  fs::create_directories(dir / "scenarios");
  fs::copy(test_support::source_path("scenarios/small.yaml"), dir / "scenarios/small.yaml");

  // SUMO's stderr is captured in a private file, unlinked at once: nothing of it is left in TMPDIR.
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  setenv("TMPDIR", tmp.c_str(), 1);
  const Process p = start({"run", (dir / "scenarios/small.yaml").string(), "--out", (dir / "out").string(), "--days", "2", "-q"},
                          "badnet");
  unsetenv("TMPDIR");
  EXPECT_EQ(wait_exit(p), 1);
  for (const auto& e : fs::directory_iterator(tmp))  // only this test's own stderr file
    EXPECT_EQ(e.path().filename().string().rfind("ergopark-sumo", 0), std::string::npos) << e.path();
  const std::string err = read(p.stderr_file);
  const auto error_line = err.find("error: ");
  ASSERT_NE(error_line, std::string::npos) << err;
  EXPECT_EQ(err.find('\n', error_line), err.size() - 1) << "the error is the last line, and one line: " << err;
  EXPECT_NE(err.find("small.net.xml", error_line), std::string::npos) << err;
}

TEST(BadInput, ScenarioNamingALocationTheNetworkLacksIsRefusedWithoutOutput) {
  const fs::path dir = fresh("badlocation");
  fs::create_directories(dir);
  std::string text = read(test_support::source_path("scenarios/small.yaml"));
  text.replace(text.find("name: suburb2"), 13, "name: suburb9");
  const std::size_t at = text.find("network: ../networks/small");
  text.replace(at, 26, "network: " + test_support::source_path("networks/small").string());
  std::ofstream(dir / "bad.yaml") << text;
  const Process p = start({"run", (dir / "bad.yaml").string(), "--out", (dir / "out").string()}, "badlocation");
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("location 'suburb9'"), std::string::npos) << read(p.stderr_file);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(BadInput, NetworkLackingANamedParkingAreaIsRefusedWithoutOutput) {
  const fs::path dir = fresh("lackingarea");
  fs::create_directories(dir / "networks");
  fs::copy(test_support::source_path("networks/small"), dir / "networks/small", fs::copy_options::recursive);
  fs::copy(test_support::source_path("networks/vtypes.add.xml"), dir / "networks/vtypes.add.xml");
  std::string parking = read(dir / "networks/small/parking.add.xml");
  parking.replace(parking.find("id=\"pa_s2\""), 11, "id=\"pa_sX\"");
  std::ofstream(dir / "networks/small/parking.add.xml", std::ios::trunc) << parking;
  fs::create_directories(dir / "scenarios");
  fs::copy(test_support::source_path("scenarios/small.yaml"), dir / "scenarios/small.yaml");
  const Process p = start({"run", (dir / "scenarios/small.yaml").string(), "--out", (dir / "out").string()}, "lackingarea");
  EXPECT_EQ(wait_exit(p), 2);
  const std::string err = read(p.stderr_file);
  EXPECT_NE(err.find("small.yaml:"), std::string::npos) << err;
  EXPECT_NE(err.find("parking area 'pa_s2' is not defined"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// small.yaml in dir/scenarios/ with its sumo_options line replaced by `options` (the network by path).
fs::path small_with_options(const fs::path& dir, const std::string& options) {
  std::string text = read(test_support::source_path("scenarios/small.yaml"));
  const std::size_t at = text.find("sumo_options:");
  text.replace(at, text.find('\n', at) - at, "sumo_options: " + options);
  text.replace(text.find("network: ../networks/small"), 26, "network: " + test_support::source_path("networks/small").string());
  fs::create_directories(dir);
  std::ofstream(dir / "options.yaml") << text;
  return dir / "options.yaml";
}

// Only simulation options reach SUMO: one that writes files, opens a port, replaces what ergopark
// loads or ends SUMO early is refused by name, by `check` as by `run`, in the scenario as on the
// command line, before anything is created.
TEST(BadInput, SumoOptionsOutsideTheAllowListAreRefusedByName) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"[--save-configuration, /tmp/x.cfg]", "--save-configuration"}, {"[--tripinfo-output, /tmp/t.xml]", "--tripinfo-output"},
      {"[--output-prefix, /tmp/]", "--output-prefix"}, {"[--log, /tmp/l]", "--log"}, {"[--remote-port, \"8813\"]", "--remote-port"},
      {"[--version]", "--version"}, {"[--help]", "--help"}, {"[-c, x.sumocfg]", "-c"}, {"[--net-file=x.net.xml]", "--net-file"},
      {"[--end, \"10\"]", "--end"}, {"[--seed, \"3\"]", "--seed"}, {"[--time-to-teleport]", "--time-to-teleport"},
      {"[--no-warnings, \"1\"]", "'1'"}, {"[{a: b}]", "sumo_options[0]"},
      // An allowed option's value is checked by kind: never a path or another option.
      {"[--time-to-teleport, --tripinfo-output=/tmp/t.xml]", "'--time-to-teleport': expected a number, found '--tripinfo-output=/tmp/t.xml'"},
      {"[--routing-algorithm, ../../etc/passwd]", "'--routing-algorithm': expected one of dijkstra, astar, CH, CHWrapper, found '../../etc/passwd'"},
      {"[--collision.action=/tmp/x]", "'--collision.action': expected one of none, warn, teleport, remove, found '/tmp/x'"},
      {"[--time-to-teleport=nan]", "expected a number, found 'nan'"}, {"[--eager-insert=/tmp/x]", "found '/tmp/x'"}};
  for (const auto& [options, named] : cases) {
    const fs::path dir = fresh("sumooption");
    const fs::path scenario = small_with_options(dir, options);
    for (const std::string command : {"check", "run"}) {
      std::vector<std::string> args{command, scenario.string()};
      if (command == "run") args.insert(args.end(), {"--out", (dir / "out").string()});
      const Process p = start(args, "sumooption");
      EXPECT_EQ(wait_exit(p), 2) << command << " " << options;
      EXPECT_NE(read(p.stderr_file).find(named), std::string::npos) << options << ": " << read(p.stderr_file);
      EXPECT_FALSE(fs::exists(dir / "out")) << options;
    }
  }
  const fs::path dir = fresh("sumooption_cli");
  const fs::path scenario = small_with_options(dir, "[--time-to-teleport, \"300\", --eager-insert, --no-warnings, \"true\"]");
  EXPECT_EQ(run({"check", scenario.string()}, "sumooption_ok"), 0) << read(test_support::scratch_path("ergopark_faults_sumooption_ok.stderr"));
  const Process p = start({"run", scenario.string(), "--out", (dir / "out").string(), "--sumo-option=--remote-port",
                           "--sumo-option=8813"}, "sumooption_cli");
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("--sumo-option: SUMO option '--remote-port' is not allowed"), std::string::npos)
      << read(p.stderr_file);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A copy of networks/small (and vtypes.add.xml) with scenarios/small.yaml beside it, in dir; edit(layout)
// changes the copy's layout.json, and the scenario's text has `from` replaced by `to`.
fs::path small_copy(const fs::path& dir, const std::function<void(nlohmann::json&)>& edit, const std::string& from = "",
                    const std::string& to = "") {
  fs::create_directories(dir / "networks");
  fs::copy(test_support::source_path("networks/small"), dir / "networks/small", fs::copy_options::recursive);
  fs::copy(test_support::source_path("networks/vtypes.add.xml"), dir / "networks/vtypes.add.xml");
  nlohmann::json layout = nlohmann::json::parse(read(dir / "networks/small/layout.json"));
  edit(layout);
  std::ofstream(dir / "networks/small/layout.json", std::ios::trunc) << layout.dump(1);
  fs::create_directories(dir / "scenarios");
  std::string text = read(test_support::source_path("scenarios/small.yaml"));
  if (!from.empty()) text.replace(text.find(from), from.size(), to);
  std::ofstream(dir / "scenarios/small.yaml") << text;
  return dir / "scenarios/small.yaml";
}

// Inputs that crashed a run (an empty list to draw from) or gave silently wrong results (an area
// counted twice, capacities SUMO does not have, references no population can meet, a step longer than
// the day) are refused by `check` as by `run`: exit 2, the key named, nothing created.
TEST(BadInput, NetworksAndScenariosThatCrashedOrMisledAreRefused) {
  const auto keep = [](nlohmann::json&) {};
  struct Case {
    std::string name;
    std::function<void(nlohmann::json&)> edit;
    std::string from, to, message;
  };
  const std::vector<Case> cases{
      {"no_origins", [](nlohmann::json& j) { j["origins"] = nlohmann::json::array(); }, "", "", "origins: expected at least one edge"},
      {"origins_missing", [](nlohmann::json& j) { j.erase("origins"); }, "", "", "layout.json: origins: missing"},
      {"origins_not_a_list", [](nlohmann::json& j) { j["origins"] = 3; }, "", "", "layout.json: origins: expected a list"},
      {"empty_city", [](nlohmann::json& j) { j["locations"]["city"] = nlohmann::json::array(); }, "", "",
       "locations.city: expected at least one parking area"},
      {"area_twice", [](nlohmann::json& j) { j["locations"]["suburb2"].push_back("pa_s1"); }, "", "",
       "parking area 'pa_s1' is already listed under suburb1"},
      {"capacity_contradicts", [](nlohmann::json& j) { j["capacities"]["pa_s1"] = 400; }, "", "",
       "capacities.pa_s1: 400 spaces, but"},
      {"capacity_above_network", keep, "reference: 75\n", "reference: 75\n    capacity: 600\n",
       "suburbs[0].capacity: expected at most the 250 parking spaces"},
      {"references_above_n", keep, "reference: 105", "reference: 240", "expected references summing to at most the number of drivers 300"},
      {"step_longer_than_day", keep, "day_end_s: 5400", "day_end_s: 5400\n  step_length_s: 6000", "step_length_s: expected a step"},
      {"step_too_short", keep, "day_end_s: 5400", "day_end_s: 5400\n  step_length_s: 0.0001", "step_length_s: expected a step"}};
  for (const Case& c : cases) {
    const fs::path dir = fresh("misled_" + c.name);
    const fs::path scenario = small_copy(dir, c.edit, c.from, c.to);
    for (const std::string command : {"check", "run"}) {
      std::vector<std::string> args{command, scenario.string()};
      if (command == "run") args.insert(args.end(), {"--out", (dir / "out").string()});
      const Process p = start(args, "misled");
      EXPECT_EQ(wait_exit(p), 2) << c.name << " " << command << ": " << read(p.stderr_file);
      EXPECT_NE(read(p.stderr_file).find(c.message), std::string::npos) << c.name << ": " << read(p.stderr_file);
      EXPECT_FALSE(fs::exists(dir / "out")) << c.name;
    }
  }
}

// A checkpoint is input too: its counts face the command line's limits, and a missing or mistyped key
// is named (not nlohmann's exception text).
TEST(BadInput, CheckpointWithCountsOutOfRangeIsRefused) {
  const std::string scenario = read(test_support::source_path("scenarios/paper.yaml"));
  // The scenario's fingerprint as ergopark records it (64-bit FNV-1a, hex): an input list that is right, so
  // that each case fails at its own key.
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : scenario) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  char fingerprint[17];
  std::snprintf(fingerprint, sizeof fingerprint, "%016llx", static_cast<unsigned long long>(hash));
  const std::vector<std::pair<std::string, std::string>> cases{
      {"\"workers\": 0", "workers"}, {"\"workers\": -1", "workers"}, {"\"runs\": 0", "runs"},
      {"\"runs\": 18446744073709551615", "runs"}, {"\"steps\": 1.5", "steps"}, {"\"batches_merged\": 9", "batches_merged"},
      {"\"policy\": null", "policy"}, {"\"scenario_text\": null", "scenario_text"}, {"\"sumo_options\": 3", "sumo_options"},
      {"\"trace\": \"yes\"", "trace"}, {"\"inputs\": null", "inputs"}, {"\"gui\": 1", "gui"},
      {"\"window_from\": 3", "window_from"}};
  for (const auto& [field, key] : cases) {
    const fs::path dir = fresh("badcheckpoint");
    fs::create_directories(dir);
    nlohmann::json j = {{"scenario_path", test_support::source_path("scenarios/paper.yaml").string()},
                        {"scenario_text", scenario}, {"policy", "controlled"}, {"runs", 2}, {"steps", 3}, {"seed", 1},
                        {"threads", 1}, {"workers", 1}, {"window_from", 1}, {"sumo_outputs", false}, {"trace", false},
                        {"sumo_options", nlohmann::json::array()}, {"batches_merged", 0},
                        {"inputs", {{test_support::source_path("scenarios/paper.yaml").lexically_normal().string(), fingerprint}}},
                        {"gui", false}, {"connect", ""},
                        {"keep_checkpoint", false}, {"resume_command", ""}};
    j.merge_patch(nlohmann::json::parse("{" + field + "}"));
    std::ofstream(dir / "checkpoint.json") << j.dump();
    const Process p = start({"ensemble", "--resume", dir.string(), "-q"}, "badcheckpoint");
    EXPECT_EQ(wait_exit(p), 2) << field;
    const std::string err = read(p.stderr_file);
    EXPECT_NE(err.find("checkpoint.json: " + key + ": "), std::string::npos) << field << ": " << err;
    EXPECT_EQ(err.find("json.exception"), std::string::npos) << field << ": " << err;
    EXPECT_FALSE(fs::exists(dir / "stats.csv")) << field;
  }
}

// Every file of the network folder and vtypes.add.xml beside it is fingerprinted: a resume after one
// changed would mix runs of two networks.
TEST(InterruptSumo, ResumeRefusesAChangedNetworkFile) {
  const fs::path dir = fresh("changed_network");
  const fs::path scenario = small_copy(dir, [](nlohmann::json&) {});
  ASSERT_NO_FATAL_FAILURE(interrupt_after_a_batch(
      {"ensemble", scenario.string(), "--runs", "4", "--days", "2", "--workers", "1", "-q"}, dir / "out", "changed_network"));
  std::ofstream(dir / "networks/vtypes.add.xml", std::ios::app) << "<!-- edited -->\n";
  const Process p = start({"ensemble", "--resume", (dir / "out").string(), "-q"}, "changed_network_resume");
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("vtypes.add.xml: changed since the interrupted run"), std::string::npos)
      << read(p.stderr_file);
}


// A worker that dies says why on its standard error (an assertion, std::terminate): that last message
// reaches the user in the error line, with the signal (the plant library here prints and aborts).
TEST(Worker, DyingWorkersLastMessageReachesTheUser) {
  const fs::path dir = fresh("dying_worker");
  setenv("ERGOPARK_SUMO_PLUGIN", ERGOPARK_DYING_PLANT, 1);
  const Process p = start({"ensemble", test_support::source_path("scenarios/small.yaml").string(), "--runs", "2",
                           "--days", "1", "--workers", "1", "-q", "--out", dir.string()},
                          "dying_worker");
  unsetenv("ERGOPARK_SUMO_PLUGIN");
  EXPECT_EQ(wait_exit(p), 1);
  const std::string err = read(p.stderr_file);
  const auto error_line = err.find("error: ");
  ASSERT_NE(error_line, std::string::npos) << err;
  EXPECT_NE(err.find("killed by signal 6", error_line), std::string::npos) << err;
  EXPECT_NE(err.find("its last message: dying_plant: cannot go on without a network", error_line), std::string::npos) << err;
  EXPECT_EQ(err.find("--resume"), std::string::npos) << "a failure is not suggested a resume: " << err;
}

// A full disk (here a file size limit, which fails writes the same way) is reported as the write that
// failed first, with the system's reason, not as a later write of what finished.
TEST(Io, FullDiskNamesTheWriteThatFailedFirst) {
  const fs::path dir = fresh("full_disk");
  rlimit previous{};
  getrlimit(RLIMIT_FSIZE, &previous);
  const rlimit small{200 * 1024, previous.rlim_max};
  // The first checkpoint (with the statistics of 1000 steps, written a second in) exceeds the limit; so
  // would stats.csv. The run is too long to end before that, however fast the machine: the failed
  // checkpoint is what ends it (else the hang guard does).
  setrlimit(RLIMIT_FSIZE, &small);
  const auto old_handler = signal(SIGXFSZ, SIG_IGN);  // inherited: a write past the limit fails with EFBIG
  const Process p = start({"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--runs", "100000000",
                           "--steps", "1000", "--threads", "1", "-q", "--out", dir.string()},
                          "full_disk");
  signal(SIGXFSZ, old_handler);
  setrlimit(RLIMIT_FSIZE, &previous);
  EXPECT_EQ(wait_exit_within(p), 1);
  const std::string err = read(p.stderr_file);
  const auto error_line = err.find("error: ");
  ASSERT_NE(error_line, std::string::npos) << err;
  EXPECT_NE(err.find("error: cannot write " + (dir / "checkpoint.json").string() + " (write): File too large", error_line),
            std::string::npos) << err;
  EXPECT_NE(err.find("stats.csv"), std::string::npos) << "the later failure is a warning: " << err;
  EXPECT_FALSE(has_temporaries(dir));
}

// --gui where there is no display fails at once, before anything is created (sumo-gui would exit
// and libtraci wait a minute for it).
TEST(BadInput, GuiWithoutADisplayIsRefusedAtOnce) {
  const fs::path dir = fresh("no_display");
  std::vector<std::pair<std::string, std::string>> displays;
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"})
    if (getenv(name)) displays.emplace_back(name, getenv(name));
  for (const auto& [name, value] : displays) unsetenv(name.c_str());
  const Process p = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--out", dir.string(),
                           "--gui"}, "no_display");
  for (const auto& [name, value] : displays) setenv(name.c_str(), value.c_str(), 1);
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("--gui: no display to open sumo-gui on"), std::string::npos) << read(p.stderr_file);
  EXPECT_FALSE(fs::exists(dir));
}

// --max-day-wall-s only makes sense where a step is a SUMO day.
TEST(BadInput, MaxDayWallTimeNeedsASumoScenario) {
  const fs::path dir = fresh("wall_abstract");
  const Process p = start({"ensemble", test_support::source_path("scenarios/paper.yaml").string(), "--out", dir.string(),
                           "--max-day-wall-s", "5"}, "wall_abstract");
  EXPECT_EQ(wait_exit(p), 2);
  EXPECT_NE(read(p.stderr_file).find("--max-day-wall-s: expected a SUMO scenario"), std::string::npos) << read(p.stderr_file);
  EXPECT_FALSE(fs::exists(dir));
}

// A home that cannot reach an area is found by `check`, every such pair at once (exit 2), not on the day
// a run first draws it. Here the one road out of the west homes' ring (hwa_hwm) admits no cars, so none
// of its 4 homes reaches any of the 8 areas: 32 pairs.
TEST(SumoFailure, CheckNamesEveryUnreachablePair) {
  const fs::path dir = fresh("unreachable");
  const fs::path scenario = small_copy(dir, [](nlohmann::json&) {});
  const fs::path net = dir / "networks/small/small.net.xml";
  std::string text = read(net);
  const std::string lane = "<lane id=\"hwa_hwm_0\"";
  const std::size_t lane_at = text.find(lane);
  ASSERT_NE(lane_at, std::string::npos);
  text.replace(lane_at, lane.size(), lane + " disallow=\"passenger\"");
  std::ofstream(net, std::ios::trunc) << text;
  const Process p = start({"check", scenario.string()}, "unreachable");
  EXPECT_EQ(wait_exit(p), 2);
  const std::string err = read(p.stderr_file);
  std::size_t pairs = 0;
  for (std::size_t at = err.find("no route from origin edge"); at != std::string::npos;
       at = err.find("no route from origin edge", at + 1))
    ++pairs;
  EXPECT_EQ(pairs, 32U) << err;
  for (const std::string pair : {"'hwb_hwa' to parking area 'pa_cbd_0'", "'hwc_hwe' to parking area 'pa_s2'"})
    EXPECT_NE(err.find(pair), std::string::npos) << pair << ": " << err;
  EXPECT_EQ(err.find("'hxb_hxa'"), std::string::npos) << "an east home reaches every area: " << err;
  EXPECT_NE(err.find("layout.json: origins: "), std::string::npos) << err;
  EXPECT_EQ(run({"check", test_support::source_path("scenarios/small.yaml").string()}, "reachable"), 0)
      << read(test_support::scratch_path("ergopark_faults_reachable.stderr"));
}

// A day slower than --max-day-wall-s fails its run with a message saying so (exit 1), keeps the
// checkpoint and suggests no resume (it would crawl again).
TEST(SumoFailure, DaySlowerThanMaxDayWallTimeFailsItsRun) {
  const fs::path dir = fresh("slow_day");
  const Process p = start({"ensemble", test_support::source_path("scenarios/small.yaml").string(), "--runs", "1",
                           "--days", "2", "--workers", "1", "-q", "--out", dir.string(), "--max-day-wall-s", "0.01"},
                          "slow_day");
  EXPECT_EQ(wait_exit(p), 1);
  const std::string err = read(p.stderr_file);
  EXPECT_NE(err.find("error: SUMO day 0 of run 0 took longer than --max-day-wall-s 0.01 s of wall time"),
            std::string::npos) << err;
  EXPECT_EQ(err.find("--resume"), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(dir / "checkpoint.json"));
  EXPECT_EQ(nlohmann::json::parse(read(dir / "checkpoint.json")).at("max_day_wall_s"), 0.01);
}

// --connect to a port where nothing listens ends in seconds with a message naming it (libtraci alone
// retried for a minute, then said "send failed: Broken pipe").
TEST(SumoFailure, ConnectToAClosedPortFailsPromptly) {
  const fs::path dir = fresh("closed_port");
  // A port nothing listens on: bound, named, released.
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  socklen_t length = sizeof address;
  getsockname(s, reinterpret_cast<sockaddr*>(&address), &length);
  close(s);
  const std::string where = "127.0.0.1:" + std::to_string(ntohs(address.sin_port));
  const Process p = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--out", dir.string(),
                           "--connect", where, "-q"}, "closed_port");
  // Promptly is a count of tries, not a time: the message says how many it made (libtraci alone made
  // 60, then said "Broken pipe"). The wait is only guarded against a hang.
  EXPECT_EQ(wait_exit_within(p), 1);
  const std::string err = read(p.stderr_file);
  EXPECT_NE(err.find("cannot connect to " + where + " (5 tries, a second apart)"), std::string::npos) << err;
  EXPECT_EQ(err.find("Broken pipe"), std::string::npos) << err;

  // A Ctrl-C while it tries is a stop (130), not a failure. It tries once libtraci says it retries (on
  // the standard output).
  const Process stopped = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--out",
                                 (dir / "stopped").string(), "--connect", where, "-q"}, "closed_port_stopped", {}, false, true);
  const ::testing::AssertionResult trying = wait_until(
      stopped, [&] { return read(stopped.stdout_file).find("Retrying") != std::string::npos; }, "retry of the connection");
  kill(stopped.pid, SIGINT);
  EXPECT_EQ(wait_exit_within(stopped), 130) << read(stopped.stderr_file);
  EXPECT_TRUE(trying);
}

// SUMO's own outputs of a day get their names only once the day is over: an interrupted run leaves
// the day it was in under *.part and every earlier day complete. Files ergopark writes there are never
// written through a planted symlink (sumo_options.txt, demand.rou.xml's temporary, SUMO's .part).
// Off a terminal, each finished day is logged on a line of its own; `run` suggests no resume.
TEST(InterruptSumo, CutDayLeavesNoTruncatedOutputsAndPlantedLinksAreNotFollowed) {
  const fs::path dir = fresh("cut_day");
  const fs::path out = dir / "out";
  const Process p = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--days", "3", "--seed", "3",
                           "--out", out.string()}, "cut_day");
  const fs::path day0 = out / "sumo/run0/day0", day1 = out / "sumo/run0/day1";
  // Stopped in day 1 (of 3): once day 0 is logged and SUMO writes day 1's outputs.
  const ::testing::AssertionResult in_day1 = wait_until(p, [&] {
    return fs::exists(day1 / "tripinfo.xml.part") && read(p.stderr_file).find("progress: 1/3 days") != std::string::npos;
  }, "day 1 under way");
  kill(p.pid, SIGINT);
  ASSERT_EQ(wait_exit_within(p), 130) << read(p.stderr_file);
  ASSERT_TRUE(in_day1);
  EXPECT_EQ(read(p.stderr_file).find("--resume"), std::string::npos) << read(p.stderr_file);
  EXPECT_NE(read(p.stderr_file).find("progress: 1/3 days"), std::string::npos) << read(p.stderr_file);
  const std::string tripinfo = read(day0 / "tripinfo.xml");
  EXPECT_NE(tripinfo.find("</tripinfos>"), std::string::npos) << "day 0 is complete";
  EXPECT_FALSE(fs::exists(day0 / "tripinfo.xml.part"));
  EXPECT_FALSE(fs::exists(day1 / "tripinfo.xml")) << "day 1 was cut: no final name";
  EXPECT_TRUE(fs::exists(day1 / "tripinfo.xml.part"));
  EXPECT_NE(read(day0 / "sumo_options.txt").find((day0 / "tripinfo.xml").string() + "\n"), std::string::npos)
      << "the options name the final outputs, to replay the day";
  EXPECT_FALSE(has_temporaries(out));

  // Links planted where the resumed run writes (it starts run 0 again) to files that must stay as they are.
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "keep me\n";
  fs::remove(day0 / "sumo_options.txt");
  for (const fs::path& link : {day0 / "sumo_options.txt", day0 / "demand.rou.xml.tmp", day0 / "tripinfo.xml.part"})
    fs::create_symlink(victim, link);
  const Process resumed = start({"run", "--resume", out.string()}, "cut_day_resume");
  ASSERT_EQ(wait_exit(resumed), 0) << read(resumed.stderr_file);
  EXPECT_EQ(read(victim), "keep me\n");
  EXPECT_FALSE(fs::is_symlink(day0 / "sumo_options.txt"));
  EXPECT_NE(read(day0 / "sumo_options.txt").find("--tripinfo-output"), std::string::npos);
  for (const char* day : {"day0", "day1", "day2"})
    EXPECT_NE(read(out / "sumo/run0" / day / "tripinfo.xml").find("</tripinfos>"), std::string::npos) << day;
  const std::string log = read(resumed.stderr_file);
  for (const char* line : {"progress: 1/3 days", "progress: 2/3 days", "progress: 3/3 days"})
    EXPECT_NE(log.find(line), std::string::npos) << line << ": " << log;
}

// While SUMO runs, a worker's standard error goes to a private capture file; a crash or abort there
// (in SUMO, say) copies the file's tail out first, so its last words still reach the user. Here the
// words are planted in the capture and the worker is sent SIGABRT, or SIGSEGV (a crash in SUMO): the
// parent survives it and reports the worker's signal.
TEST(SumoFailure, WorkerAbortingInsideSumoPassesOnItsLastWords) {
  for (const int sig : {SIGABRT, SIGSEGV}) {
    const fs::path dir = fresh("abort_in_sumo");
    const Process p = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--days", "3", "-q", "--out",
                             dir.string()}, "abort_in_sumo");
    const auto capturing = [](pid_t w) {
      std::error_code error;
      return fs::read_symlink(fs::path("/proc") / std::to_string(w) / "fd/2", error).string().find("ergopark-sumo") !=
             std::string::npos;
    };
    pid_t worker = -1;
    for (int i = 0; i < 3000 && worker < 0; ++i) {
      std::this_thread::sleep_for(10ms);
      for (pid_t w : children_of(p.pid))
        if (capturing(w)) worker = w;
    }
    ASSERT_GT(worker, 0) << "no worker capturing SUMO's stderr";
    const int capture = open((fs::path("/proc") / std::to_string(worker) / "fd/2").c_str(), O_WRONLY | O_APPEND);
    ASSERT_GE(capture, 0);
    const std::string words = "Error: planted last words\n";
    ASSERT_EQ(write(capture, words.data(), words.size()), static_cast<ssize_t>(words.size()));
    close(capture);
    kill(worker, sig);
    EXPECT_EQ(wait_exit(p), 1);
    const std::string err = read(p.stderr_file);
    EXPECT_NE(err.find("was killed by signal " + std::to_string(sig) + " (" + strsignal(sig) +
                       "); its last message: Error: planted last words"),
              std::string::npos)
        << err;
  }
}
// A server at 127.0.0.1 (a port the system picks) for --connect that is no SUMO. Silent, it never
// accepts: the kernel completes the handshake into its backlog, so to the client it accepted and never
// answers. With `noise`, it accepts and sends what a web server would (the first four bytes read as a
// TraCI length of about 1.2 GB), then nothing more.
class FakeServer {
 public:
  explicit FakeServer(bool noise) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    EXPECT_EQ(::listen(fd_, 8), 0);
    EXPECT_EQ(::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length), 0);
    port_ = ntohs(address.sin_port);
    if (noise)
      thread_ = std::thread([this] {
        client_ = ::accept(fd_, nullptr, nullptr);
        const std::string text = "HTTP/1.1 400 Bad Request\r\nContent-Length: 0\r\n\r\n";
        if (client_ >= 0) {
          EXPECT_EQ(::write(client_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
        }
      });
  }
  FakeServer(const FakeServer&) = delete;
  FakeServer& operator=(const FakeServer&) = delete;
  ~FakeServer() {
    ::shutdown(fd_, SHUT_RDWR);  // ends an accept still waiting
    if (thread_.joinable()) thread_.join();
    if (client_ >= 0) ::close(client_);
    ::close(fd_);
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int fd_ = -1, client_ = -1;
  int port_ = 0;
  std::thread thread_;
};

// A --connect server that accepts and never answers, or answers with noise, fails the run as a SUMO
// failure does (exit 1, one error line naming the server) once --connect-timeout-s has passed without an
// answer, also with --max-day-wall-s (which a read that never returns would never reach).
TEST(SumoFailure, ConnectToAServerThatNeverAnswersTimesOut) {
  for (const bool noise : {false, true})
    for (const bool day_limit : {false, true}) {
      const FakeServer server(noise);
      const fs::path dir = fresh("connect_silent");
      std::vector<std::string> args{"run", test_support::source_path("scenarios/small.yaml").string(), "--days", "1", "-q",
                                    "--out", dir.string(), "--connect", server.address(), "--connect-timeout-s", "2"};
      if (day_limit) args.insert(args.end(), {"--max-day-wall-s", "1"});
      const Process p = start(args, "connect_silent");
      EXPECT_EQ(wait_exit_within(p), 1) << noise << day_limit;
      const std::string err = read(p.stderr_file);
      EXPECT_NE(err.find("error: "), std::string::npos) << err;
      EXPECT_NE(err.find("no answer from the SUMO at " + server.address() + " within 2 s"), std::string::npos)
          << noise << day_limit << ": " << err;
    }
}

// SIGTERM while waiting on a server that never answers (the default timeout, 30 s, far off) stops the
// run as a stop (exit 130), not a failure and not after the timeout: the guard here is below it.
TEST(InterruptSumo, StopWhileWaitingOnASilentServer) {
  const FakeServer server(false);
  const fs::path dir = fresh("connect_stop");
  const Process p = start({"run", test_support::source_path("scenarios/small.yaml").string(), "--days", "1", "-q", "--out",
                           dir.string(), "--connect", server.address()},
                          "connect_stop");
  ASSERT_TRUE(wait_until(p, [&] { return !children_of(p.pid).empty(); }, "a worker started"));
  std::this_thread::sleep_for(2s);  // the worker is in libtraci's handshake by now
  kill(p.pid, SIGTERM);
  EXPECT_EQ(wait_exit_within(p, std::chrono::seconds(20)), 130) << read(p.stderr_file);
}

}  // namespace
}  // namespace ergopark
