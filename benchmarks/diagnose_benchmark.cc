// Wall time of a whole diagnosis (docs/PERFORMANCE.md, "Diagnosis"): the base fit, every
// residual test, and every applicable effect fitted and cross-validated.
//   - a 120-row constant-speed sweep (speed and torque only), target < 1 s;
//   - a 30,000-row time-ordered log with position, temperature and load columns (every
//     effect applicable, LuGre included), target < 10 s.
// Both hide a position-independent effect (quadratic drag) so that the named effect's
// residual tests run as well. A third, a 3,000-row log of speed reversals with LuGre
// hidden, times the search for LuGre's basin when it is there to be found; a fourth, a
// 1,000-row log with a ripple and a drag hidden, the fit of a candidate beside a partner.
// Each runs on one thread; BM_DiagnoseScaling* run the long log and the two-effect log on
// one thread and on two (and on all cores), interleaved.

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "frictune/data/speed_sweep.h"
#include "frictune/diagnose/diagnosis.h"
#include "frictune/diagnose/diagnosis_json.h"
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

DiagnoseOptions OnThreads(int threads) {
  DiagnoseOptions options;
  options.threads = threads;
  return options;
}

// The diagnosis on one thread, as the figures of docs/PERFORMANCE.md before diagnose ran
// its candidates in parallel were measured; BM_DiagnoseScaling* time more threads.
void Run(benchmark::State& state, const Measurements& data) {
  for (auto _ : state) {
    const Diagnosis d = Diagnose(data, FrictionModel(), OnThreads(1));
    benchmark::DoNotOptimize(d.rms_after);
    state.counters["candidates"] = static_cast<double>(d.candidates.size());
  }
  state.counters["rows"] = static_cast<double>(data.size());
}

Measurements Sweep120() {
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep("log:0.02:5:30");
  motion.samples_per_speed = 2;
  return GenerateMeasurements(HiddenDrag(), motion, 0.02, 1);
}

Measurements Log30000() {
  SyntheticMotion motion = testing::TimedLog(SyntheticMotion::Kind::kSinusoid, 2.0, 0.2, 0.01, 150.0,
                                            {"time", "position", "temperature", "load"});
  motion.loads = {0.0, 1.5};
  motion.temperature_start = 25.0;
  motion.temperature_end = 40.0;
  return GenerateMeasurements(HiddenDrag(), motion, 0.02, 1);
}

Measurements HiddenLugre3000() {
  const ParameterizedModel truth = testing::Truth({ParseEffect("lugre")}, {{"sigma0", 2000.0}, {"sigma1", 4.0}});
  const SyntheticMotion motion = testing::TimedLog(SyntheticMotion::Kind::kReversals, 1.0, 0.5, 0.002, 6.0, {"time"});
  return GenerateMeasurements(truth, motion, 0.02, 1);
}

// Two effects hidden in the 1,000-row log of the diagnosis tests (cogging and churning
// drag, CoggingAndDragOnALogAreFoundOneAfterTheOther): the ripple's structure is gone
// only with the drag beside it, so the first step fits that pair besides the candidates.
Measurements CoggingAndDrag1000() {
  const ParameterizedModel truth =
      testing::Truth({ParseEffect("position-ripple"), ParseEffect("quadratic-viscous")},
                     {{"ripple_period", 0.4}, {"ripple_a1", 0.2}, {"ripple_b1", 0.1}, {"ripple_a2", 0.05},
                      {"ripple_b2", 0.05}, {"cq_pos", 0.1}, {"cq_neg", 0.05}});
  return GenerateMeasurements(truth, testing::SinusoidLog(), 0.02, 9);
}

void BM_DiagnoseSweep120(benchmark::State& state) { Run(state, Sweep120()); }
BENCHMARK(BM_DiagnoseSweep120)->Unit(benchmark::kMillisecond);

void BM_DiagnoseLog30000(benchmark::State& state) { Run(state, Log30000()); }
BENCHMARK(BM_DiagnoseLog30000)->Unit(benchmark::kSecond)->Iterations(1);

void BM_DiagnoseHiddenLugre3000(benchmark::State& state) { Run(state, HiddenLugre3000()); }
BENCHMARK(BM_DiagnoseHiddenLugre3000)->Unit(benchmark::kSecond)->Iterations(3);

void BM_DiagnoseCoggingAndDrag1000(benchmark::State& state) { Run(state, CoggingAndDrag1000()); }
BENCHMARK(BM_DiagnoseCoggingAndDrag1000)->Unit(benchmark::kSecond)->Iterations(3);

// One thread against state.range(0) threads (0 = all cores), interleaved: each iteration
// diagnoses the data on one thread, then on the others, so that both see the same
// machine. Time is the multi-thread diagnoses'; counters one_s and many_s per diagnosis,
// speedup = one_s / many_s, and same = 1 when every pair gave the same diagnosis (its
// JSON, every number and word of it).
void DiagnoseScaling(benchmark::State& state, const Measurements& data) {
  const int threads = static_cast<int>(state.range(0));
  double one = 0.0, many = 0.0;
  bool same = true;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const std::string single = DiagnosisToJson(Diagnose(data, FrictionModel(), OnThreads(1))).dump();
    const auto one_end = std::chrono::steady_clock::now();
    const std::string multi = DiagnosisToJson(Diagnose(data, FrictionModel(), OnThreads(threads))).dump();
    const auto many_end = std::chrono::steady_clock::now();
    one += std::chrono::duration<double>(one_end - start).count();
    many += std::chrono::duration<double>(many_end - one_end).count();
    same = same && single == multi;
    state.SetIterationTime(std::chrono::duration<double>(many_end - one_end).count());
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["one_s"] = one / runs;
  state.counters["many_s"] = many / runs;
  state.counters["speedup"] = one / many;
  state.counters["same"] = same;
}

void BM_DiagnoseScalingLog30000(benchmark::State& state) { DiagnoseScaling(state, Log30000()); }
BENCHMARK(BM_DiagnoseScalingLog30000)->ArgName("threads")->Arg(2)->Arg(0)->UseManualTime()
    ->Unit(benchmark::kSecond)->Iterations(2);

void BM_DiagnoseScalingCoggingAndDrag1000(benchmark::State& state) {
  DiagnoseScaling(state, CoggingAndDrag1000());
}
BENCHMARK(BM_DiagnoseScalingCoggingAndDrag1000)->ArgName("threads")->Arg(2)->Arg(0)->UseManualTime()
    ->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
