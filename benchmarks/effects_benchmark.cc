// The cost of effects: J_e per sample for the base model and for each effect (the
// template FrictionModel::Torque row by row, and the vectorised fast path of every static
// model),
// Ceres on each single-effect model and the separable solver on a composed model, all on
// the 100-sample Table 2 sweep (data/table2_n100.csv). Each fit reports the J_e it
// reached, so time and quality are read together.

#include <benchmark/benchmark.h>

#include <string>

#include "frictune/identify/model_data.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/pipeline.h"
#include "table2_sweep.h"

namespace frictune {
namespace {

// The Table 2 sweep with the columns every effect reads, synthesised in row order: time
// 10 ms apart, the position the speeds integrate to, a warm-up from 20 to 60 degC and
// payloads of 0, 5 and 10 kg in turn. Only the speed and torque carry the sweep; the other
// columns make every model evaluable, so the timings compare like with like.
const Measurements& Table2WithColumns() {
  static const Measurements data = [] {
    Measurements sweep = Table2Sweep();
    const std::size_t n = sweep.size();
    double position = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      position += sweep.speed[i] * 0.01;
      sweep.signals["time"].push_back(0.01 * i);
      sweep.signals["position"].push_back(position);
      sweep.signals["temperature"].push_back(20.0 + 40.0 * i / (n - 1));
      sweep.signals["load"].push_back(5.0 * (i % 3));
    }
    return sweep;
  }();
  return data;
}

// The base model (empty name) or one effect, with the options its evaluation needs.
FrictionModel ModelOf(const std::string& effect) {
  if (effect.empty()) return FrictionModel();
  return FrictionModel(ParseEffectList(effect == "temperature" ? "temperature:reference=40" : effect));
}

const char* const kEffects[] = {"",        "stribeck-exponent", "quadratic-viscous",
                                "position-ripple", "temperature", "load-dependent",
                                "inertia", "lugre"};

// J_e at the middle of the default box, by `path` (0: ModelObjective::Cost, the
// vectorised fast path for a static model; 1: the template row by row).
void BM_CostPerSample(benchmark::State& state, const std::string& effect, int path) {
  const Measurements& data = Table2WithColumns();
  const FrictionModel model = ModelOf(effect);
  const ModelObjective objective(model, PrepareModelData(data, model));
  const ParameterLayout layout = model.Layout(ScaleOf(data));
  const std::vector<double> p = layout.InitialPoint(layout.DefaultBounds());
  for (auto _ : state) {
    const double cost = path == 0 ? objective.Cost(p.data()) : objective.TemplateCost(p.data());
    benchmark::DoNotOptimize(cost);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(data.size()));
  // Seconds per sample, printed with an SI prefix (e.g. "12.3n").
  state.counters["s_per_sample"] = benchmark::Counter(
      static_cast<double>(data.size()), benchmark::Counter::kIsIterationInvariantRate |
                                            benchmark::Counter::kInvert);
}

// A whole identification by `method`, without the uncertainty estimate that follows it.
void BM_Identify(benchmark::State& state, const std::string& method, const std::string& effects) {
  const Measurements& data = Table2WithColumns();
  PipelineOptions options;
  options.uncertainty = false;
  const IdentificationPipeline pipeline(method, options);
  const FrictionModel model = effects.empty() ? FrictionModel() : FrictionModel(ParseEffectList(effects));
  const DataScale scale = ScaleOf(data);
  const ParameterBounds bounds = DefaultBounds(model, scale);
  Fit fit;
  for (auto _ : state) {
    fit = pipeline.Identify(data, model, scale, bounds);
    const double& cost = fit.cost;
    benchmark::DoNotOptimize(cost);
  }
  state.counters["J_e"] = fit.cost;
  state.counters["evaluations"] = static_cast<double>(fit.evaluations);
}

const bool kRegistered = [] {
  for (const char* effect : kEffects) {
    const std::string name = *effect ? effect : "base";
    benchmark::RegisterBenchmark(("BM_CostPerSample/template/" + name).c_str(), BM_CostPerSample,
                                 std::string(effect), 1);
    if (!ModelOf(effect).IsDynamic()) {
      benchmark::RegisterBenchmark(("BM_CostPerSample/fast/" + name).c_str(), BM_CostPerSample,
                                   std::string(effect), 0);
    }
    benchmark::RegisterBenchmark(("BM_Ceres/" + name).c_str(), BM_Identify, std::string("ceres"),
                                 std::string(effect))
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("BM_Separable/base", BM_Identify, std::string("separable"),
                               std::string())
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Separable/quadratic-viscous+stribeck-exponent", BM_Identify,
                               std::string("separable"),
                               std::string("quadratic-viscous,stribeck-exponent"))
      ->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
