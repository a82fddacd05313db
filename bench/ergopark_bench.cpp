// Speed of the abstract loop: the paper's ensemble end to end (statistics and stats.csv included), the
// ensemble against the number of drivers, raw driver decisions of a heterogeneous population, a
// homogeneous class's draws driver by driver against one multinomial, and the merge of one batch's message.
#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>

namespace {

using namespace ergopark;

scenario::Scenario paper() {
  return scenario::load_scenario(std::filesystem::path(ERGOPARK_SOURCE_DIR) / "scenarios/paper.yaml");
}

loop::StepStatistics run(const scenario::Scenario& s, std::size_t runs, std::size_t steps, std::size_t threads) {
  loop::EnsembleOptions options;
  options.runs = runs;
  options.steps = steps;
  options.seed = 1;
  options.threads = threads;
  return loop::run_ensemble(s.feedback_loop(), [&s] { return std::make_unique<abstract::AbstractPlant>(s.classes); },
                            s.signal_layout(), options);
}

// The paper's 1000 runs x 1000 steps, N = 100, and its stats.csv written to disk.
void PaperEnsemble(benchmark::State& state) {
  const scenario::Scenario s = paper();
  const auto threads = static_cast<std::size_t>(state.range(0));
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "ergopark_bench_stats.csv";
  for (auto _ : state) {
    const loop::StepStatistics stats = run(s, 1000, 1000, threads);
    app::write_stats_csv(out, s.signal_layout(), stats);
  }
  state.counters["runs_per_s"] = benchmark::Counter(1000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(PaperEnsemble)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Ensemble throughput (driver decisions per second) against the number of drivers N, paper classes
// scaled up: 32 runs x 50 steps.
void EnsembleByDrivers(benchmark::State& state) {
  scenario::Scenario s = paper();
  const auto drivers = static_cast<std::size_t>(state.range(0));
  s.classes[0].count = drivers / 5;
  s.classes[1].count = drivers - drivers / 5;
  const auto threads = static_cast<std::size_t>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(run(s, 32, 50, threads));
  state.counters["decisions_per_s"] =
      benchmark::Counter(32.0 * 50.0 * static_cast<double>(drivers) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}
BENCHMARK(EnsembleByDrivers)
    ->ArgsProduct({{100, 1000, 10000, 100000, 1000000}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One step of 1e5 distinct drivers (mixed logit: each driver its own incentive weight and bias), each
// thread its own population, generator and workspace.
void HeterogeneousDecisions(benchmark::State& state) {
  std::vector<choice::DriverClass> classes = paper().classes;
  for (auto& c : classes) {
    c.count *= 1000;
    c.taste = choice::Taste{2.0, 5.0};
  }
  random::Rng rng = random::make_rng(1, static_cast<std::uint64_t>(state.thread_index()));
  const choice::Population population(classes, rng);
  choice::Population::Workspace ws = population.make_workspace();
  std::vector<double> counts(population.num_classes() * population.num_locations());
  const std::vector<double> incentive{4.5, 5.5};
  for (auto _ : state) {
    population.sample(incentive, rng, ws, counts);
    benchmark::DoNotOptimize(counts.data());
  }
  state.counters["decisions_per_s"] = benchmark::Counter(
      static_cast<double>(population.num_drivers()) * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}
BENCHMARK(HeterogeneousDecisions)->Threads(1)->Threads(2)->UseRealTime();

// One step's draws of a homogeneous class of n drivers (the paper's combustion class scaled), driver by
// driver (arg 0) or as one multinomial (arg 1): where they cross is choice::kMultinomialFrom.
void GroupDraws(benchmark::State& state) {
  std::vector<choice::DriverClass> classes{paper().classes.back()};
  classes[0].count = static_cast<std::size_t>(state.range(0));
  random::Rng rng = random::make_rng(1, 0);
  const choice::Population population(classes, rng, state.range(1) == 1 ? 1 : std::numeric_limits<std::size_t>::max());
  choice::Population::Workspace ws = population.make_workspace();
  std::vector<double> counts(population.num_locations());
  const std::vector<double> incentive{4.5, 5.5};
  for (auto _ : state) {
    population.sample(incentive, rng, ws, counts);
    benchmark::DoNotOptimize(counts.data());
  }
}
BENCHMARK(GroupDraws)->ArgsProduct({{16, 32, 64, 128, 256, 1024, 8192, 65536}, {0, 1}})->ArgNames({"drivers", "at_once"});

// Rank 0's own work for each batch another MPI rank sends (tools/bench_mpi_scaling.py's model): a paper
// batch's table (1000 steps) read from its message and merged in order.
void MergeBatchMessage(benchmark::State& state) {
  const scenario::Scenario s = paper();
  const loop::StepStatistics batch = run(s, loop::kRunsPerBatch, 1000, 1);
  const std::vector<double> message = loop::serialise(batch);
  loop::StepStatistics received(batch.steps(), batch.signals());
  loop::OrderedMerge merge(loop::StepStatistics(batch.steps(), batch.signals()), 0);
  std::size_t b = 0;
  for (auto _ : state) {
    received.read_flat(message);
    merge.offer(b++, received);
  }
  state.counters["message_bytes"] = static_cast<double>(message.size() * sizeof(double));
}
BENCHMARK(MergeBatchMessage)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
