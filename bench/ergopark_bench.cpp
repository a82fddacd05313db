// Speed of the abstract loop: the paper's ensemble end to end (statistics and stats.csv included), the
// ensemble against the number of drivers, raw driver decisions of a heterogeneous population, a
// homogeneous class's draws driver by driver against one multinomial, the merge of one batch's message,
// and `ergopark estimate`'s likelihoods on Swissmetro (the logit, the mixture by simulation).
#include "abstract/abstract_plant.hpp"
#include "app/output.hpp"
#include "estimate/data_table.hpp"
#include "estimate/likelihood.hpp"
#include "estimate/mixed_logit.hpp"
#include "estimate/model.hpp"
#include "loop/ensemble.hpp"
#include "scenario/scenario.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <limits>
#include <optional>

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

// Swissmetro's design for a model of scenarios/estimation/, or nothing (a skip) when the data is absent.
std::optional<estimate::Design> swissmetro(const estimate::ModelSpec& model, benchmark::State& state) {
  const std::filesystem::path data = std::filesystem::path(ERGOPARK_SOURCE_DIR) / "../shared/data/swissmetro.dat";
  if (!std::filesystem::exists(data)) {
    state.SkipWithError((data.string() + " is absent (tools/get_swissmetro.sh fetches Biogeme's copy)").c_str());
    return std::nullopt;
  }
  return estimate::make_design(model, estimate::read_table(data.string()));
}

estimate::ModelSpec estimation_model(const char* file) {
  return estimate::read_model((std::filesystem::path(ERGOPARK_SOURCE_DIR) / "scenarios/estimation" / file).string());
}

// Near the optimum of test_01 (ASC_CAR, ASC_TRAIN, ASC_SM, B_TIME, B_COST) and of the mixture (B_TIME_S
// after B_TIME).
const Eigen::VectorXd kLogitPoint = (Eigen::VectorXd(5) << -0.15, -0.7, 0.0, -1.28, -1.08).finished();
const Eigen::VectorXd kMixturePoint = (Eigen::VectorXd(6) << 0.14, -0.4, 0.0, -2.26, 1.66, -1.29).finished();

// One evaluation of test_01's logit: value and gradient (arg 0) or with the Hessian and scores (arg 1).
void SwissmetroLogitEvaluation(benchmark::State& state) {
  const estimate::ModelSpec m = estimation_model("swissmetro-logit.yaml");
  const auto d = swissmetro(m, state);
  if (!d) return;
  const estimate::LogitLikelihood f(*d);
  const auto need = state.range(0) == 1 ? estimate::Need::hessian : estimate::Need::value_and_gradient;
  for (auto _ : state) benchmark::DoNotOptimize(f.evaluate(kLogitPoint, need).value);
}
BENCHMARK(SwissmetroLogitEvaluation)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// One evaluation of the normal mixture's simulated likelihood, 6,768 observations x arg 0 Halton draws
// on arg 2 threads: value and gradient (arg 1 = 0) or with the Hessian and scores (1). The draws are made
// once, outside the timing.
void SwissmetroMixtureSimulation(benchmark::State& state) {
  estimate::ModelSpec m = estimation_model("swissmetro-normal-mixture.yaml");
  const auto d = swissmetro(m, state);
  if (!d) return;
  m.integration = {estimate::IntegrationMethod::simulation, 1e-10, static_cast<std::size_t>(state.range(0)), 1,
                   estimate::Sequence::halton};
  const estimate::MixedLikelihood f(m, *d, m.integration, static_cast<std::size_t>(state.range(2)));
  const auto need = state.range(1) == 1 ? estimate::Need::hessian : estimate::Need::value_and_gradient;
  for (auto _ : state) benchmark::DoNotOptimize(f.evaluate(kMixturePoint, need).value);
  state.counters["draws_per_s"] = benchmark::Counter(static_cast<double>(d->observations()) * static_cast<double>(state.range(0)) *
                                                         static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(SwissmetroMixtureSimulation)
    ->ArgsProduct({{1000, 10000}, {0, 1}, {1, 2}})
    ->ArgNames({"draws", "hessian", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Making the mixture's 6,768 x 10,000 Halton draws (normal quantiles included) on arg 0 threads.
void SwissmetroMixtureDraws(benchmark::State& state) {
  estimate::ModelSpec m = estimation_model("swissmetro-normal-mixture.yaml");
  const auto d = swissmetro(m, state);
  if (!d) return;
  m.integration = {estimate::IntegrationMethod::simulation, 1e-10, 10000, 1, estimate::Sequence::halton};
  for (auto _ : state) benchmark::DoNotOptimize(estimate::MixedLikelihood(m, *d, m.integration, static_cast<std::size_t>(state.range(0))));
}
BENCHMARK(SwissmetroMixtureDraws)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
