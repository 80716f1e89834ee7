// Wall time of a whole diagnosis (docs/PERFORMANCE.md, "Diagnosis"): the base fit, every
// residual test, and every applicable effect fitted and cross-validated.
//   - a 120-row constant-speed sweep (speed and torque only), target < 1 s;
//   - a 30,000-row time-ordered log with position, temperature and load columns (every
//     effect applicable, LuGre included), target < 10 s.
// Both hide a position-independent effect (quadratic drag) so that the named effect's
// residual tests run as well. A third, a 3,000-row log of speed reversals with LuGre
// hidden, times the search for LuGre's basin when it is there to be found; a fourth, a
// 1,000-row log with a ripple and a drag hidden, the fit of a candidate beside a partner.

#include <benchmark/benchmark.h>

#include <cmath>

#include "frictune/diagnose/diagnosis.h"
#include "frictune/friction/synthetic.h"
#include "../tests/diagnose/hidden_effect_data.h"  // the logs of the diagnosis tests

namespace frictune {
namespace {

ParameterizedModel HiddenDrag() {
  ParameterizedModel truth = PaperTable2Model();
  truth.model = FrictionModel({ParseEffect("quadratic-viscous")});
  truth.params.push_back(0.02);
  truth.params.push_back(0.02);
  return truth;
}

void Run(benchmark::State& state, const Measurements& data) {
  for (auto _ : state) {
    const Diagnosis d = Diagnose(data, FrictionModel(), DiagnoseOptions{});
    benchmark::DoNotOptimize(d.rms_after);
    state.counters["candidates"] = static_cast<double>(d.candidates.size());
  }
  state.counters["rows"] = static_cast<double>(data.size());
}

void BM_DiagnoseSweep120(benchmark::State& state) {
  SyntheticMotion motion;
  for (int k = 0; k < 30; ++k) {
    const double v = 0.02 * std::pow(250.0, k / 29.0);
    motion.speeds.push_back(v);
    motion.speeds.push_back(-v);
  }
  motion.samples_per_speed = 2;
  const Measurements data = GenerateMeasurements(HiddenDrag(), motion, 0.02, 1);
  Run(state, data);
}
BENCHMARK(BM_DiagnoseSweep120)->Unit(benchmark::kMillisecond);

void BM_DiagnoseLog30000(benchmark::State& state) {
  SyntheticMotion motion = testing::TimedLog(SyntheticMotion::Kind::kSinusoid, 2.0, 0.2, 0.01, 150.0,
                                            {"time", "position", "temperature", "load"});
  motion.loads = {0.0, 1.5};
  motion.temperature_start = 25.0;
  motion.temperature_end = 40.0;
  const Measurements data = GenerateMeasurements(HiddenDrag(), motion, 0.02, 1);
  Run(state, data);
}
BENCHMARK(BM_DiagnoseLog30000)->Unit(benchmark::kSecond)->Iterations(1);

void BM_DiagnoseHiddenLugre3000(benchmark::State& state) {
  const ParameterizedModel truth = testing::Truth({ParseEffect("lugre")}, {{"sigma0", 2000.0}, {"sigma1", 4.0}});
  const SyntheticMotion motion = testing::TimedLog(SyntheticMotion::Kind::kReversals, 1.0, 0.5, 0.002, 6.0, {"time"});
  const Measurements data = GenerateMeasurements(truth, motion, 0.02, 1);
  Run(state, data);
}
BENCHMARK(BM_DiagnoseHiddenLugre3000)->Unit(benchmark::kSecond)->Iterations(3);

// Two effects hidden in the 1,000-row log of the diagnosis tests (cogging and churning
// drag, CoggingAndDragOnALogAreFoundOneAfterTheOther): the ripple's structure is gone
// only with the drag beside it, so the first step fits that pair besides the candidates.
void BM_DiagnoseCoggingAndDrag1000(benchmark::State& state) {
  const ParameterizedModel truth =
      testing::Truth({ParseEffect("position-ripple"), ParseEffect("quadratic-viscous")},
                     {{"ripple_period", 0.4}, {"ripple_a1", 0.2}, {"ripple_b1", 0.1}, {"ripple_a2", 0.05},
                      {"ripple_b2", 0.05}, {"cq_pos", 0.1}, {"cq_neg", 0.05}});
  const Measurements data = GenerateMeasurements(truth, testing::SinusoidLog(), 0.02, 9);
  Run(state, data);
}
BENCHMARK(BM_DiagnoseCoggingAndDrag1000)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
