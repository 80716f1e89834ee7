// Time to build an HTML report: the result JSON a command writes (measurements, model
// curves and residuals; or a trajectory) and the page with everything inlined.

#include <benchmark/benchmark.h>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/synthetic.h"
#include "frictune/report/curves_json.h"
#include "frictune/report/fit_json.h"
#include "frictune/report/html_report.h"
#include "frictune/report/run_info.h"
#include "frictune/sim/simulation.h"

namespace frictune {
namespace {

// A sweep of `rows` samples (half each direction) and the identify report of the true model.
void BM_IdentifyReport(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0));
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep("log:0.02:5:" + std::to_string(rows / 2));
  const Measurements data = GenerateMeasurements(PaperTable2Model(), motion, 0.02, 1);
  Fit fit;
  fit.method = "separable";
  fit.layout = fit.model.Layout(DataScale{});
  fit.params = PaperTable2Model().params;
  fit.identified.assign(fit.params.size(), true);
  fit.bounds = fit.layout.DefaultBounds();
  std::size_t bytes = 0;
  for (auto _ : state) {
    nlohmann::json json = FitToJson(fit);
    json["measurements"] = MeasurementsJson(data);
    AddFitCurves(fit, data, &json);
    StampRun("identify", "frictune identify sweep.csv", "sweep.csv", &json);
    const std::string page = RenderHtmlReport({json});
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["rows"] = rows;
  state.counters["page_MB"] = bytes / 1e6;
}
BENCHMARK(BM_IdentifyReport)->Arg(80)->Arg(30000)->Unit(benchmark::kMillisecond);

// The simulate report of the default 10 s run (10,001 samples); the simulation itself is
// outside the timing.
void BM_SimulateReport(benchmark::State& state) {
  const SimulationConfig config;
  const SimulationResult result = Simulate(config);
  std::size_t bytes = 0;
  for (auto _ : state) {
    nlohmann::json json = SimulationResultToJson(config, result);
    json["trajectory"] = TrajectoryToJson(result.trajectory);
    StampRun("simulate", "frictune simulate", "", &json);
    const std::string page = RenderHtmlReport({json});
    bytes = page.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["samples"] = static_cast<double>(result.trajectory.size());
  state.counters["page_MB"] = bytes / 1e6;
}
BENCHMARK(BM_SimulateReport)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
