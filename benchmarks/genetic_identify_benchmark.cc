// The genetic-algorithm identifier on the 100-sample Table 2 sweep, on 1 and 2 threads
// and the default, beside the floor of the same number of bare cost evaluations, the
// GA on the base model written out by hand (and all three interleaved run by run,
// BM_GaInterleaved), the GA against its floor on sweeps of 30 to 1,000 rows
// (BM_GaAgainstFloorBySize), the GA's breeding alone against that floor
// (BM_BreedingAlone), one thread against two interleaved (BM_GaScaling) and pagmo2's sga
// on the same problem.
//
//   build/benchmarks/genetic_identify_benchmark --benchmark_counters_tabular=true
//
// Counters: J_e of the result and `global` = 1 when it lies in the global basin
// (J_e < 0.1; the deceptive local minimum has J_e = 0.80, the optimum 0.01819).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/genetic_identifier.h"
#include "frictune/identify/objective.h"
#include "genetic_operators.h"
#include "table2_sweep.h"

#ifdef FRICTUNE_HAVE_PAGMO
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#endif

namespace frictune {
namespace {

constexpr int kPopulation = 300;     // M, paper section 3.3
constexpr int kGenerations = 10000;  // T
constexpr double kGlobalBasin = 0.1;

// A sweep the GA runs on: the rows prepared for the base model, the default search box,
// J_e, and a population's worth of points drawn uniformly in the box, at which the floor
// evaluates J_e.
struct GaSweep {
  explicit GaSweep(const Measurements& sweep)
      : data(PrepareModelData(sweep, FrictionModel())),
        bounds(DefaultBounds(FrictionModel(), ScaleOf(sweep))),
        objective(FrictionModel(), data) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    points.assign(kPopulation, std::vector<double>(StribeckParameters::kSize));
    for (auto& p : points) {
      for (int i = 0; i < StribeckParameters::kSize; ++i) {
        p[i] = bounds.lower[i] + unit(rng) * (bounds.upper[i] - bounds.lower[i]);
      }
    }
  }
  ModelData data;
  ParameterBounds bounds;
  ModelObjective objective;
  std::vector<std::vector<double>> points;
};

const GaSweep& Table2() {
  static const GaSweep sweep(Table2Sweep());
  return sweep;
}

// items_per_second: samples per second (1e9 / items_per_second = ns per sample).
void BM_StribeckCost(benchmark::State& state) {
  const ModelObjective& objective = Table2().objective;
  const std::vector<std::vector<double>>& points = Table2().points;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(objective.Cost(points[i].data()));
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(objective.size()));
}
BENCHMARK(BM_StribeckCost);

// The two GAs: frictune's default (four islands, ln vs genes, decade mutation steps) and
// the paper's section 3.3 exactly (--preset paper: one population, linear genes, uniform
// steps). Both M = 300, T = 10,000.
enum Variant : int { kFrictune = 0, kPaper = 1 };

Fit RunGa(Variant variant, int threads, std::uint64_t seed, const GaSweep& sweep = Table2()) {
  GeneticAlgorithm::Options options =
      variant == kPaper ? GeneticAlgorithm::Paper() : GeneticAlgorithm::Options{};
  options.threads = threads;
  options.seed = seed;
  IdentifyProblem problem;
  problem.data = &sweep.data;
  problem.bounds = sweep.bounds;
  const auto scales = variant == kPaper ? GeneticIdentifier::SearchScales::kLinear
                                        : GeneticIdentifier::SearchScales::kLayout;
  return GeneticIdentifier(options, scales).Identify(problem);
}

constexpr int kSeeds = 10;  // seeds 1-10, one per iteration

// J_e of `sweep` at `evaluations` points, its population's worth of random ones in turn:
// the bare cost of that many evaluations.
double BareCosts(std::int64_t evaluations, const GaSweep& sweep = Table2()) {
  double sum = 0.0;
  for (std::int64_t i = 0; i < evaluations; ++i) {
    sum += sweep.objective.Cost(sweep.points[i % kPopulation].data());
  }
  return sum;
}

// The `evaluations` of the GA's runs of seeds 1-10 on one thread (a branch term counting
// one half), run once per variant.
const std::vector<std::int64_t>& GaEvaluations(Variant variant) {
  static std::vector<std::int64_t> counts[2];
  if (counts[variant].empty()) {
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      counts[variant].push_back(RunGa(variant, 1, seed).evaluations);
    }
  }
  return counts[variant];
}

// The floor: as many bare J_e evaluations as the GA makes over seeds 1-10, divided by
// 10: the time of one run if the GA cost nothing but its evaluations.
void BM_CostFloor(benchmark::State& state) {
  const Variant variant = static_cast<Variant>(state.range(0));
  const std::vector<std::int64_t>& counts = GaEvaluations(variant);
  const std::int64_t evaluations =
      std::accumulate(counts.begin(), counts.end(), std::int64_t{0}) / kSeeds;
  for (auto _ : state) benchmark::DoNotOptimize(BareCosts(evaluations));
  state.counters["evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_CostFloor)->ArgName("paper")->Arg(kFrictune)->Arg(kPaper)
    ->Unit(benchmark::kMillisecond)->Iterations(kSeeds);

// The full GA on `threads` threads (0 = the default); one seed per iteration, so every
// thread count runs the same ten searches.
void BM_Ga(benchmark::State& state) {
  const Variant variant = static_cast<Variant>(state.range(0));
  std::uint64_t seed = 1;
  double global = 0.0;
  double cost = 0.0;
  double evaluations = 0.0;
  for (auto _ : state) {
    const Fit fit = RunGa(variant, static_cast<int>(state.range(1)), seed++);
    cost = fit.cost;
    evaluations += static_cast<double>(fit.evaluations);
    global += fit.cost < kGlobalBasin;
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["J_e_last"] = cost;
  state.counters["global_share"] = global / runs;
  state.counters["evaluations"] = evaluations / runs;
}
BENCHMARK(BM_Ga)->ArgNames({"paper", "threads"})
    ->Args({kFrictune, 1})->Args({kFrictune, 2})->Args({kFrictune, 0})->Args({kPaper, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(kSeeds);

// The same GA on the base model written out by hand, as frictune did before the
// composable model: the vectorised branch terms called directly, on the box of the
// base model's eight parameters with ln vs searched. BM_Ga/paper:0/threads:1 over this
// is what the model's layout and dispatch cost the GA.
BoxProblem BasePathBox() {
  const ModelObjective& objective = Table2().objective;
  BoxProblem box;
  box.lower = Table2().bounds.lower;
  box.upper = Table2().bounds.upper;
  box.log_scale.assign(StribeckParameters::kSize, false);
  box.log_scale[StribeckParameters::kVsPos] = box.log_scale[StribeckParameters::kVsNeg] = true;
  box.cost = [&objective](const double* x) { return objective.Cost(x); };
  box.block_of = {0, 0, 0, 0, 1, 1, 1, 1};
  box.block_cost = [&objective](int branch, const double* x) {
    return objective.BlockCost(branch, x);
  };
  return box;
}

void BM_PaperGaBasePath(benchmark::State& state) {
  const BoxProblem box = BasePathBox();
  std::uint64_t seed = 1;
  double global = 0.0;
  for (auto _ : state) {
    GeneticAlgorithm::Options options;
    options.threads = 1;
    options.seed = seed++;
    global += GeneticAlgorithm(options).Minimize(box).cost < kGlobalBasin;
  }
  state.counters["global_share"] = global / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PaperGaBasePath)->Unit(benchmark::kMillisecond)->Iterations(10);

// Wall and thread CPU time, in seconds.
struct Times {
  double wall = 0.0, cpu = 0.0;
  static Times Now() {
    timespec cpu;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                .count(),
            static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec)};
  }
  Times operator-(const Times& start) const { return {wall - start.wall, cpu - start.cpu}; }
  Times& operator+=(const Times& more) {
    wall += more.wall;
    cpu += more.cpu;
    return *this;
  }
};

// The GA on one thread, the hand-written base-model path and the floor interleaved,
// seed by seed: run s of the GA, run s of the base path, then as many bare J_e
// evaluations as run s of the GA made. On a shared machine whose load changes from one
// second to the next, these ratios are fairer than those of benchmarks run a minute
// apart. All three run on the calling thread, so its CPU time is theirs. Time is the
// GA's; counters per run in ms, and the ratios on wall and CPU time.
void BM_GaInterleaved(benchmark::State& state) {
  const BoxProblem base_path = BasePathBox();
  Times ga, base, floor;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const Times start = Times::Now();
    const Fit fit = RunGa(kFrictune, 1, seed);
    const Times ga_end = Times::Now();
    GeneticAlgorithm::Options options;
    options.threads = 1;
    options.seed = seed++;
    benchmark::DoNotOptimize(GeneticAlgorithm(options).Minimize(base_path));
    const Times base_end = Times::Now();
    benchmark::DoNotOptimize(BareCosts(fit.evaluations));
    const Times floor_end = Times::Now();
    ga += ga_end - start;
    base += base_end - ga_end;
    floor += floor_end - base_end;
    state.SetIterationTime((ga_end - start).wall);
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["ga_ms"] = 1e3 * ga.wall / runs;
  state.counters["base_ms"] = 1e3 * base.wall / runs;
  state.counters["floor_ms"] = 1e3 * floor.wall / runs;
  state.counters["ga/floor"] = ga.wall / floor.wall;
  state.counters["ga/base"] = ga.wall / base.wall;
  state.counters["ga/floor_cpu"] = ga.cpu / floor.cpu;
  state.counters["ga/base_cpu"] = ga.cpu / base.cpu;
}
BENCHMARK(BM_GaInterleaved)->UseManualTime()->Unit(benchmark::kMillisecond)
    ->Iterations(kSeeds);

// A sweep of `samples` rows laid out as data/table2_n100.csv: the paper's Table 2 friction
// at samples / 2 log-spaced speeds in [0.02, 5] rad/s and their negatives, with 0.02 N*m
// of torque noise (seed 1).
const GaSweep& SweepOfSize(int samples) {
  static std::map<int, std::unique_ptr<GaSweep>> sweeps;
  std::unique_ptr<GaSweep>& sweep = sweeps[samples];
  if (!sweep) {
    SyntheticMotion motion;
    motion.speeds = ParseSpeedSweep("log:0.02:5:" + std::to_string(samples / 2));
    sweep = std::make_unique<GaSweep>(GenerateMeasurements(PaperTable2Model(), motion, 0.02, 1));
  }
  return *sweep;
}

// The GA on one thread against the floor of its evaluations, interleaved seed by seed as
// in BM_GaInterleaved, on sweeps of 30 to 1,000 rows (seeds 1-5). The GA's own work
// (breeding, decoding, bookkeeping) is the same for any sweep, while an evaluation's
// cost grows with the rows, so ga/floor says how much the GA adds to its evaluations on a
// sweep of that size. Time is the GA's; counters per run in ms.
void BM_GaAgainstFloorBySize(benchmark::State& state) {
  const GaSweep& sweep = SweepOfSize(static_cast<int>(state.range(0)));
  Times ga, floor;
  double evaluations = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const Times start = Times::Now();
    const Fit fit = RunGa(kFrictune, 1, seed++, sweep);
    const Times ga_end = Times::Now();
    benchmark::DoNotOptimize(BareCosts(fit.evaluations, sweep));
    const Times floor_end = Times::Now();
    ga += ga_end - start;
    floor += floor_end - ga_end;
    evaluations += static_cast<double>(fit.evaluations);
    state.SetIterationTime((ga_end - start).wall);
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["ga_ms"] = 1e3 * ga.wall / runs;
  state.counters["floor_ms"] = 1e3 * floor.wall / runs;
  state.counters["ga/floor"] = ga.wall / floor.wall;
  state.counters["ga/floor_cpu"] = ga.cpu / floor.cpu;
  state.counters["evaluations"] = evaluations / runs;
}
BENCHMARK(BM_GaAgainstFloorBySize)->ArgName("samples")->Arg(30)->Arg(100)->Arg(300)->Arg(1000)
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);

// The GA's breeding alone, with the shipped operators and nothing else: a run's worth of
// generations of frictune's GA (four islands of 75, T = 10,000, the p_m schedule, decade
// steps) bred from populations whose genes are drawn in the box and whose terms and costs
// are evaluated once, then never again, so that no evaluation, decoding or bookkeeping
// is timed. Seed by seed, it alternates with the floor of run s's evaluations, and
// `breed/floor` is the share of the floor that breeding alone takes. Since the GA is
// its evaluations (which take about the floor's time) plus its breeding plus more,
// GA / floor is at least about 1 + breed/floor: a GA within 1.3 x of its floor needs
// breed/floor below 0.3 before anything else it does.
void BM_BreedingAlone(benchmark::State& state) {
  const std::vector<std::int64_t>& evaluations = GaEvaluations(kFrictune);
  const BoxProblem box = BasePathBox();
  const internal::GeneLayout genes(box.lower, box.upper, box.block_of, box.log_scale);
  const GeneticAlgorithm::Options options;
  const int d = box.Dimension();
  const int blocks = box.Blocks();
  const int size = options.population / options.islands;
  Times breed, floor;
  std::int64_t bred = 0;
  std::size_t run = 0;
  for (auto _ : state) {
    std::vector<internal::Population> parents, children;
    std::vector<internal::Rng> streams;
    for (int k = 0; k < options.islands; ++k) {
      streams.emplace_back(1000 * (run + 1) + k);
      parents.emplace_back(size, d, blocks, genes.log_genes);
      children.emplace_back(size, d, blocks, genes.log_genes);
      for (int i = 0; i < size; ++i) {
        double* x = parents[k].Genes(i);
        for (int j = 0; j < d; ++j) {
          genes.Set(j,
                    genes.lower[j] +
                        internal::UnitDraw(streams[k]) * (genes.upper[j] - genes.lower[j]),
                    x);
        }
        double* terms = parents[k].Terms(i);
        for (int b = 0; b < blocks; ++b) terms[b] = box.block_cost(b, x);
        parents[k].costs[i] = std::accumulate(terms, terms + blocks, 0.0);
      }
    }
    const Times start = Times::Now();
    for (int t = 1; t < options.generations; ++t) {
      const double p_m = internal::MutationProbability(options, t - 1);
      for (int k = 0; k < options.islands; ++k) {
        internal::Breed(options, p_m, genes, streams[k], parents[k], &children[k]);
        std::swap(parents[k], children[k]);
      }
    }
    benchmark::DoNotOptimize(parents.data());
    const Times breed_end = Times::Now();
    benchmark::DoNotOptimize(BareCosts(evaluations[run % evaluations.size()]));
    const Times floor_end = Times::Now();
    breed += breed_end - start;
    floor += floor_end - breed_end;
    bred += static_cast<std::int64_t>(options.generations - 1) * options.population;
    state.SetIterationTime((breed_end - start).wall);
    ++run;
  }
  const double runs = static_cast<double>(state.iterations());
  state.counters["breed_ms"] = 1e3 * breed.wall / runs;
  state.counters["floor_ms"] = 1e3 * floor.wall / runs;
  state.counters["breed_ns"] = 1e9 * breed.wall / static_cast<double>(bred);
  state.counters["breed/floor"] = breed.wall / floor.wall;
  state.counters["breed/floor_cpu"] = breed.cpu / floor.cpu;
}
BENCHMARK(BM_BreedingAlone)->UseManualTime()->Unit(benchmark::kMillisecond)
    ->Iterations(kSeeds);

// One thread against `threads` (0 = the default), interleaved seed by seed: run s on one
// thread, then run s on `threads`, so that both see the same machine from one second to
// the next. Time is the multi-thread runs'; counters per run in ms, the speed-up
// one_ms / many_ms (ratio of the summed wall times), its median over the seeds, and
// `same` = 1 when every pair of runs gave the same result bit for bit.
void BM_GaScaling(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  Times one, many;
  std::vector<double> speedups;
  bool same = true;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const Times start = Times::Now();
    const Fit single = RunGa(kFrictune, 1, seed);
    const Times one_end = Times::Now();
    const Fit multi = RunGa(kFrictune, threads, seed++);
    const Times many_end = Times::Now();
    one += one_end - start;
    many += many_end - one_end;
    speedups.push_back((one_end - start).wall / (many_end - one_end).wall);
    same = same && single.params == multi.params && single.cost == multi.cost;
    state.SetIterationTime((many_end - one_end).wall);
  }
  std::sort(speedups.begin(), speedups.end());
  const std::size_t n = speedups.size();
  const double runs = static_cast<double>(state.iterations());
  state.counters["one_ms"] = 1e3 * one.wall / runs;
  state.counters["many_ms"] = 1e3 * many.wall / runs;
  state.counters["speedup"] = one.wall / many.wall;
  state.counters["speedup_median"] = 0.5 * (speedups[(n - 1) / 2] + speedups[n / 2]);
  state.counters["same"] = same;
}
BENCHMARK(BM_GaScaling)->ArgName("threads")->Arg(2)->Arg(0)->UseManualTime()
    ->Unit(benchmark::kMillisecond)->Iterations(kSeeds);

#ifdef FRICTUNE_HAVE_PAGMO
std::pair<pagmo::vector_double, pagmo::vector_double> PagmoBounds() {
  const ParameterBounds& bounds = Table2().bounds;
  return {bounds.lower, bounds.upper};
}

// The same problem for pagmo2: J_e of eq. (29) by frictune's vectorised objective, over
// the same default bounds.
struct StribeckPagmoProblem {
  StribeckPagmoProblem()
      : objective(std::make_shared<ModelObjective>(FrictionModel(), Table2Data())) {}
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return {objective->Cost(x.data())};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return PagmoBounds();
  }
  std::shared_ptr<ModelObjective> objective;
};

// The same J_e written as a user of pagmo2 would: a loop over the samples of eq. (28).
struct PlainStribeckPagmoProblem {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    static const FrictionModel base;
    const Measurements& data = Table2Sweep();
    double sum = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i) {
      FrictionSample sample;
      sample.speed = data.speed[i];
      const double e = data.torque[i] - base.Torque(x.data(), sample);
      sum += e * e;
    }
    return {0.5 * sum};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return PagmoBounds();
  }
};

// pagmo2's sga with its defaults, M = 300, T = 10,000; one seed per iteration.
template <typename Problem>
void BM_PagmoSga(benchmark::State& state) {
  unsigned seed = 1;
  double global = 0.0;
  double cost = 0.0;
  for (auto _ : state) {
    pagmo::problem problem{Problem{}};
    pagmo::population population{problem, kPopulation, seed};
    pagmo::sga algorithm(kGenerations, .90, 1., .02, 1., 2u, "exponential", "polynomial",
                         "tournament", seed);
    population = algorithm.evolve(population);
    cost = population.champion_f()[0];
    global += cost < kGlobalBasin;
    ++seed;
  }
  state.counters["J_e_last"] = cost;
  state.counters["global_share"] = global / static_cast<double>(state.iterations());
}
BENCHMARK_TEMPLATE(BM_PagmoSga, StribeckPagmoProblem)->Unit(benchmark::kMillisecond)
    ->Iterations(5);
BENCHMARK_TEMPLATE(BM_PagmoSga, PlainStribeckPagmoProblem)->Unit(benchmark::kMillisecond)
    ->Iterations(5);
#endif

}  // namespace
}  // namespace frictune

BENCHMARK_MAIN();
