// Each identification method on the 100-sample Table 2 sweep (data/table2_n100.csv), in
// one run beside the paper's GA. Every benchmark reports the J_e it reached as a counter,
// so the time and the quality of the fit are read together.

#include <benchmark/benchmark.h>

#include <string>

#include "frictune/identify/bounds.h"
#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/genetic_identifier.h"
#include "frictune/identify/nlopt_identifier.h"
#include "frictune/identify/separable_identifier.h"
#include "frictune/identify/uncertainty.h"
#include "table2_sweep.h"

namespace frictune {
namespace {

IdentifyProblem DefaultProblem() {
  IdentifyProblem problem;
  problem.data = &Table2Data();
  problem.bounds = DefaultBounds(FrictionModel(), ScaleOf(Table2Sweep()));
  return problem;
}

void Run(benchmark::State& state, const Identifier& identifier, const IdentifyProblem& problem) {
  Fit fit;
  for (auto _ : state) {
    fit = identifier.Identify(problem);
    // Through a const reference: the non-const DoNotOptimize of Google Benchmark 1.7 lets
    // GCC place a double in a general register and clobber it.
    const double& cost = fit.cost;
    benchmark::DoNotOptimize(cost);
  }
  state.counters["J_e"] = fit.cost;
  state.counters["evaluations"] = static_cast<double>(fit.evaluations);
}

// The paper's GA: M = 300, T = 10000, one thread (the result is the same for any count).
GeneticAlgorithm::Options PaperGa() {
  GeneticAlgorithm::Options options;
  options.threads = 1;
  return options;
}

void BM_GeneticAlgorithmPaperSettings(benchmark::State& state) {
  Run(state, GeneticIdentifier(PaperGa()), DefaultProblem());
}
BENCHMARK(BM_GeneticAlgorithmPaperSettings)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Separable(benchmark::State& state) {
  Run(state, SeparableIdentifier({}), DefaultProblem());
}
BENCHMARK(BM_Separable)->Unit(benchmark::kMicrosecond);

// From the data-derived guess, as `--method ceres` runs.
void BM_CeresFromDefaultGuess(benchmark::State& state) {
  Run(state, CeresIdentifier({}), DefaultProblem());
}
BENCHMARK(BM_CeresFromDefaultGuess)->Unit(benchmark::kMicrosecond);

void BM_CeresDoglegFromDefaultGuess(benchmark::State& state) {
  CeresIdentifier::Options options;
  options.trust_region = CeresIdentifier::TrustRegion::kDogleg;
  Run(state, CeresIdentifier(options), DefaultProblem());
}
BENCHMARK(BM_CeresDoglegFromDefaultGuess)->Unit(benchmark::kMicrosecond);

// The refinement half of ga+ceres: Ceres from the paper GA's result.
void BM_CeresFromGaResult(benchmark::State& state) {
  IdentifyProblem problem = DefaultProblem();
  static const Fit ga = GeneticIdentifier(PaperGa()).Identify(problem);
  problem.start = &ga.params;
  Run(state, CeresIdentifier({}), problem);
}
BENCHMARK(BM_CeresFromGaResult)->Unit(benchmark::kMicrosecond);

void BM_Nlopt(benchmark::State& state, const std::string& algorithm) {
  NloptIdentifier::Options options;
  options.algorithm = algorithm;
  Run(state, NloptIdentifier(options), DefaultProblem());
}
BENCHMARK_CAPTURE(BM_Nlopt, LN_BOBYQA, std::string("LN_BOBYQA"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Nlopt, LN_NELDERMEAD, std::string("LN_NELDERMEAD"))
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Nlopt, LN_SBPLX, std::string("LN_SBPLX"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Nlopt, LD_LBFGS, std::string("LD_LBFGS"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Nlopt, LD_SLSQP, std::string("LD_SLSQP"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Nlopt, GN_CRS2_LM, std::string("GN_CRS2_LM"))
    ->Unit(benchmark::kMillisecond);

// The covariance and intervals that every pipeline adds at its end.
void BM_UncertaintyAtTheOptimum(benchmark::State& state) {
  const IdentifyProblem problem = DefaultProblem();
  const Fit fit = SeparableIdentifier({}).Identify(problem);
  for (auto _ : state) {
    const FitUncertainty uncertainty = EstimateUncertainty(problem.model, *problem.data, fit.params, problem.bounds);
    benchmark::DoNotOptimize(uncertainty);
  }
}
BENCHMARK(BM_UncertaintyAtTheOptimum)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
