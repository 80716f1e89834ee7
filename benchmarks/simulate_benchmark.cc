// The paper's 10 s scenario (x_d = 0.1 sin t, 1.5 kg, ANFTSM with friction compensation,
// 1 kHz control, 4 RK4 substeps) end to end: build, run, metrics. The gain tuner calls
// this thousands of times.

#include <benchmark/benchmark.h>

#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace {

void BM_PaperScenario(benchmark::State& state, const char* controller) {
  frictune::SimulationConfig config;
  config.plant.payload = 1.5;
  config.controller = controller;
  const long periods = static_cast<long>(config.scenario.duration / config.control.sample_time);
  for (auto _ : state) {
    const frictune::SimulationResult result = frictune::Simulate(config);
    benchmark::DoNotOptimize(result.metrics.iae);
  }
  // Control periods and plant RK4 steps simulated per second of wall time.
  state.counters["control_steps/s"] =
      benchmark::Counter(static_cast<double>(periods), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rk4_steps/s"] = benchmark::Counter(
      static_cast<double>(periods * config.control.substeps), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_PaperScenario, anftsm, "anftsm")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperScenario, smc, "smc")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
