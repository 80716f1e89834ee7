// The gain tuner's inner loop. Side by side in one run: the paper's 10 s scenario through
// Simulate (trajectory kept, friction resolved per run) and through the metrics-only path
// (SimulateStream into a MetricsAccumulator, friction resolved once), and one evaluation of
// the default tuning objective (eight 4 s scenarios) on one and on two threads.

#include <benchmark/benchmark.h>

#include "frictune/sim/simulation.h"
#include "frictune/tune/objective.h"

namespace {

frictune::SimulationConfig PaperScenario() {
  frictune::SimulationConfig config;
  config.plant.payload = 1.5;
  return config;
}

void SetSimulationCounters(benchmark::State& state, const frictune::SimulationConfig& config) {
  state.counters["simulations/s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["simulated_s/s"] = benchmark::Counter(
      config.scenario.duration, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SimulateWithTrajectory(benchmark::State& state) {
  const frictune::SimulationConfig config = PaperScenario();
  for (auto _ : state) {
    const frictune::SimulationResult result = frictune::Simulate(config);
    benchmark::DoNotOptimize(result.metrics.iae);
  }
  SetSimulationCounters(state, config);
}

void BM_SimulateMetricsOnly(benchmark::State& state) {
  frictune::SimulationConfig config = PaperScenario();
  frictune::ResolveFriction(&config);
  for (auto _ : state) {
    frictune::MetricsAccumulator metrics(config.metrics);
    frictune::SimulateStream(config, [&metrics](const frictune::TrajectorySample& s) {
      metrics.Add(s);
      return true;
    });
    benchmark::DoNotOptimize(metrics.Result().iae);
  }
  SetSimulationCounters(state, config);
}

void BM_DefaultObjective(benchmark::State& state) {
  const frictune::SimulationConfig base;
  const frictune::TuningObjective objective(
      frictune::ScenariosFromJson(frictune::DefaultScenariosJson(), "defaults", base),
      frictune::DefaultVariables("anftsm"), {});
  const std::vector<double> gains = frictune::ReadVariables(objective.variables(), base);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(objective.Evaluate(gains, threads).objective);
  state.counters["evaluations/s"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["simulations/s"] = benchmark::Counter(
      static_cast<double>(objective.scenarios().size()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_SimulateWithTrajectory)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateMetricsOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DefaultObjective)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
