#include "frictune/optimize/genetic_algorithm.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <ios>
#include <vector>

namespace frictune {
namespace {

// A shifted sphere in [-5, 5]^3 with its minimum 0 at (1, -2, 0.5).
BoxProblem ShiftedSphere() {
  BoxProblem problem;
  problem.lower = {-5, -5, -5};
  problem.upper = {5, 5, 5};
  problem.cost = [](const double* x) {
    return std::pow(x[0] - 1.0, 2) + std::pow(x[1] + 2.0, 2) + std::pow(x[2] - 0.5, 2);
  };
  return problem;
}

GeneticAlgorithm::Options SmallRun() {
  GeneticAlgorithm::Options options;
  options.population = 60;
  options.generations = 400;
  options.seed = 42;
  return options;
}

TEST(GeneticAlgorithm, FindsTheMinimumOfASphere) {
  const MinimizeResult result = GeneticAlgorithm(SmallRun()).Minimize(ShiftedSphere());
  EXPECT_NEAR(result.x[0], 1.0, 1e-3);
  EXPECT_NEAR(result.x[1], -2.0, 1e-3);
  EXPECT_NEAR(result.x[2], 0.5, 1e-3);
  EXPECT_EQ(result.iterations, 400);
  EXPECT_EQ(result.best_cost_history.size(), 400u);
  EXPECT_EQ(result.termination, "generation limit reached");
}

TEST(GeneticAlgorithm, CountsTheCostCallsItMakesAndSkipsUnchangedChildren) {
  BoxProblem problem = ShiftedSphere();
  const auto sphere = problem.cost;
  std::atomic<std::int64_t> calls{0};
  problem.cost = [&calls, sphere](const double* x) {
    ++calls;
    return sphere(x);
  };
  GeneticAlgorithm::Options options = SmallRun();
  options.threads = 2;
  const MinimizeResult result = GeneticAlgorithm(options).Minimize(problem);
  EXPECT_EQ(result.evaluations, calls.load());
  // Every elite at least is carried over unevaluated after the first generation; the
  // initial population is evaluated whole.
  EXPECT_LE(result.evaluations, 60 * 400 - options.islands * 399);
  EXPECT_GE(result.evaluations, 60);
}

// The shifted sphere as a sum of three terms, one per variable.
BoxProblem SplitShiftedSphere() {
  BoxProblem problem = ShiftedSphere();
  static constexpr double kCentre[3] = {1.0, -2.0, 0.5};
  problem.block_of = {0, 1, 2};
  problem.block_cost = [](int b, const double* x) { return std::pow(x[b] - kCentre[b], 2); };
  problem.cost = [split = problem.block_cost](const double* x) {
    return split(0, x) + split(1, x) + split(2, x);
  };
  return problem;
}

TEST(GeneticAlgorithm, ASplitCostGivesTheSameSearchWithFewerEvaluations) {
  BoxProblem whole = SplitShiftedSphere();
  whole.block_of.clear();
  whole.block_cost = nullptr;
  const MinimizeResult plain = GeneticAlgorithm(SmallRun()).Minimize(whole);
  const MinimizeResult split = GeneticAlgorithm(SmallRun()).Minimize(SplitShiftedSphere());
  EXPECT_EQ(split.x, plain.x);
  EXPECT_EQ(split.best_cost_history, plain.best_cost_history);
  EXPECT_LT(split.evaluations, plain.evaluations);
}

TEST(GeneticAlgorithm, CountsSplitCostTermsProRata) {
  BoxProblem problem = SplitShiftedSphere();
  const auto split = problem.block_cost;
  std::atomic<std::int64_t> calls{0};
  problem.block_cost = [&calls, split](int b, const double* x) {
    ++calls;
    return split(b, x);
  };
  const MinimizeResult result = GeneticAlgorithm(SmallRun()).Minimize(problem);
  EXPECT_EQ(result.evaluations, (calls.load() + 1) / 3);
}

TEST(GeneticAlgorithm, ABatchedTermCostGivesTheSameSearchInOneCallAGeneration) {
  BoxProblem problem = SplitShiftedSphere();
  const auto split = problem.block_cost;
  std::atomic<std::int64_t> batches{0}, terms{0};
  problem.block_costs = [&batches, &terms, split](int count, const int* blocks,
                                                  const double* const* points, double* costs) {
    ++batches;
    terms += count;
    for (int n = 0; n < count; ++n) costs[n] = split(blocks[n], points[n]);
  };
  problem.block_cost = nullptr;  // the batch alone splits the cost
  GeneticAlgorithm::Options options = SmallRun();
  options.threads = 2;
  const MinimizeResult batched = GeneticAlgorithm(options).Minimize(problem);
  const MinimizeResult single = GeneticAlgorithm(options).Minimize(SplitShiftedSphere());
  EXPECT_EQ(batched.x, single.x);
  EXPECT_EQ(batched.best_cost_history, single.best_cost_history);
  EXPECT_EQ(batched.evaluations, single.evaluations);
  EXPECT_EQ(batched.evaluations, (terms.load() + 1) / 3);
  // One call per island and generation.
  EXPECT_EQ(batches.load(), options.islands * options.generations);
}

// The random stream and the arithmetic on the costs are part of the GA's contract: the
// identification and tuning results in docs/ come from them. The values below were
// recorded from runs on the split sphere, with frictune's defaults (islands, decade
// steps, migrations) and with the paper's GA, so that a change to the search (a draw
// added, moved or reordered, a cost summed in another order) fails here, while one that
// only makes the GA faster passes. The bits depend on the instruction set
// (-march=native fuses a * b + c into one rounding with FMA) and the optimiser, so the
// check runs where they were recorded: the optimised x86-64 build with FMA.
#if defined(__x86_64__) && defined(__FMA__) && !defined(FRICTUNE_SANITIZED)
constexpr bool kRecordedBuild = true;
#else
constexpr bool kRecordedBuild = false;
#endif

struct RecordedRun {
  double cost;
  std::vector<double> x;
  std::int64_t evaluations;
  double history_sum;  // sum of best_cost_history in order: the whole run's trajectory
};

void ExpectRecordedRun(const MinimizeResult& result, const RecordedRun& recorded) {
  double history_sum = 0.0;
  for (double cost : result.best_cost_history) history_sum += cost;
  EXPECT_EQ(result.cost, recorded.cost) << std::hexfloat << result.cost;
  ASSERT_EQ(result.x.size(), recorded.x.size());
  for (std::size_t j = 0; j < result.x.size(); ++j) {
    EXPECT_EQ(result.x[j], recorded.x[j]) << "x[" << j << "] = " << std::hexfloat << result.x[j];
  }
  EXPECT_EQ(result.evaluations, recorded.evaluations);
  EXPECT_EQ(history_sum, recorded.history_sum) << std::hexfloat << history_sum;
}

TEST(GeneticAlgorithm, ASeedGivesTheRecordedSearch) {
  if (!kRecordedBuild) GTEST_SKIP() << "the recorded bits are those of the optimised x86-64 FMA build";
  GeneticAlgorithm::Options options = SmallRun();
  options.migration_interval = 50;
  options.threads = 2;
  ExpectRecordedRun(GeneticAlgorithm(options).Minimize(SplitShiftedSphere()),
                    {0x1.74a9350a8f3afp-48,
                     {0x1.fffffe18af075p-1, -0x1.fffffffa2c616p+0, 0x1.fffffd0913272p-2},
                     1204,
                     0x1.6154feb017b7ap+1});
  GeneticAlgorithm::Options paper = GeneticAlgorithm::Paper();
  paper.population = 60;
  paper.generations = 400;
  paper.seed = 7;
  ExpectRecordedRun(GeneticAlgorithm(paper).Minimize(SplitShiftedSphere()),
                    {0x1.e0bd66e0cd9dp-15,
                     {0x1.01ad0d676d2dp+0, -0x1.ff3c676d29facp+0, 0x1.fd96f9495af8p-2},
                     1252,
                     0x1.00b5e5553e712p+3});
}

TEST(GeneticAlgorithm, RejectsAGroupingThatDoesNotFit) {
  BoxProblem problem = SplitShiftedSphere();
  problem.block_of = {0, 1};
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  problem.block_of = {0, 2, 2};  // term 1 has no variables
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  problem.block_of = {0, -1, 1};
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  // The same checks for a cost split by a batched term function alone.
  problem = SplitShiftedSphere();
  problem.block_costs = [](int, const int*, const double* const*, double*) {};
  problem.block_cost = nullptr;
  problem.block_of = {0, 1};
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
}

TEST(GeneticAlgorithm, BestCostNeverGetsWorse) {
  const MinimizeResult result = GeneticAlgorithm(SmallRun()).Minimize(ShiftedSphere());
  for (std::size_t t = 1; t < result.best_cost_history.size(); ++t) {
    EXPECT_LE(result.best_cost_history[t], result.best_cost_history[t - 1]);
  }
  EXPECT_EQ(result.best_cost_history.back(), result.cost);
}

TEST(GeneticAlgorithm, StaysInsideTheBox) {
  BoxProblem problem;
  problem.lower = {2.0, -1.0};
  problem.upper = {3.0, 1.0};
  // Unconstrained minimum (0, 5) is outside; the box optimum is (2, 1).
  problem.cost = [](const double* x) {
    if (x[0] < 2.0 || x[0] > 3.0 || x[1] < -1.0 || x[1] > 1.0) return 1e300;
    return x[0] * x[0] + std::pow(x[1] - 5.0, 2);
  };
  const MinimizeResult result = GeneticAlgorithm(SmallRun()).Minimize(problem);
  EXPECT_LT(result.cost, 1e300);
  EXPECT_NEAR(result.x[0], 2.0, 1e-3);
  EXPECT_NEAR(result.x[1], 1.0, 1e-3);
}

TEST(GeneticAlgorithm, SameSeedSameResultWhateverTheThreadCount) {
  GeneticAlgorithm::Options options = SmallRun();
  options.migration_interval = 50;  // islands meet eight times
  options.threads = 1;
  const MinimizeResult one = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  options.threads = 2;
  const MinimizeResult two = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  options.threads = 7;
  const MinimizeResult seven = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  EXPECT_EQ(one.x, two.x);
  EXPECT_EQ(one.x, seven.x);
  EXPECT_EQ(one.best_cost_history, two.best_cost_history);
  EXPECT_EQ(one.best_cost_history, seven.best_cost_history);
  EXPECT_EQ(one.evaluations, seven.evaluations);
  options.seed = 43;
  EXPECT_NE(GeneticAlgorithm(options).Minimize(ShiftedSphere()).x, one.x);
}

TEST(GeneticAlgorithm, AnEarlyStopGivesTheSameResultWhateverTheThreadCount) {
  // Threads run islands into later epochs before the stall is seen; what they did there
  // must not reach the result, nor the evaluation count. A migration every generation
  // makes 400 epochs, more than the ring of records the islands keep (one more than the
  // islands).
  GeneticAlgorithm::Options options = SmallRun();
  options.islands = 6;
  options.stall_generations = 30;
  options.stall_tolerance = 1e-3;
  for (int interval : {20, 1}) {
    options.migration_interval = interval;
    std::vector<MinimizeResult> results;
    for (int threads : {1, 2, 3, 6}) {
      options.threads = threads;
      results.push_back(GeneticAlgorithm(options).Minimize(ShiftedSphere()));
    }
    ASSERT_LT(results[0].iterations, options.generations - 20) << interval;
    for (const MinimizeResult& result : results) {
      EXPECT_EQ(result.x, results[0].x) << interval;
      EXPECT_EQ(result.iterations, results[0].iterations) << interval;
      EXPECT_EQ(result.best_cost_history, results[0].best_cost_history) << interval;
      EXPECT_EQ(result.evaluations, results[0].evaluations) << interval;
      EXPECT_EQ(result.termination, results[0].termination) << interval;
    }
  }
}

TEST(GeneticAlgorithm, IslandsRunApartBetweenMigrations) {
  // Each island searches on its own stream until the first migration, so two runs that
  // differ only in when the islands meet agree until then, and not after.
  GeneticAlgorithm::Options options = SmallRun();
  options.migration_interval = options.generations;
  options.islands = 3;
  options.threads = 3;
  const MinimizeResult together = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  options.migration_interval = 100;  // now the islands exchange their best
  const MinimizeResult migrating = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  EXPECT_NE(together.x, migrating.x);
  // Before the first migration both runs are the same search.
  for (int t = 0; t < 100; ++t) {
    EXPECT_EQ(together.best_cost_history[t], migrating.best_cost_history[t]) << t;
  }
}

TEST(GeneticAlgorithm, StopsMidwayBetweenMigrationsWithTheBestSoFar) {
  // The islands run on to the next migration before the stop is seen; the result must
  // still be the best point of the generation the run stopped at, not a later one.
  GeneticAlgorithm::Options options = SmallRun();
  options.migration_interval = 1000;
  options.stall_generations = 30;
  options.stall_tolerance = 1e-3;
  const MinimizeResult result = GeneticAlgorithm(options).Minimize(ShiftedSphere());
  ASSERT_LT(result.iterations, 400);
  EXPECT_EQ(result.best_cost_history.size(), static_cast<std::size_t>(result.iterations));
  EXPECT_EQ(result.cost, result.best_cost_history.back());
  EXPECT_EQ(ShiftedSphere().cost(result.x.data()), result.cost);
}

TEST(GeneticAlgorithm, TreatsNonFiniteCostsAsWorst) {
  BoxProblem problem = ShiftedSphere();
  const auto sphere = problem.cost;
  problem.cost = [sphere](const double* x) { return x[0] < 0.0 ? NAN : sphere(x); };
  const MinimizeResult result = GeneticAlgorithm(SmallRun()).Minimize(problem);
  EXPECT_NEAR(result.cost, 0.0, 1e-5);
}

TEST(GeneticAlgorithm, PassesOnAnExceptionFromTheCostFunction) {
  BoxProblem problem = ShiftedSphere();
  problem.cost = [](const double* x) -> double {
    if (x[0] > 4.0) throw std::runtime_error("simulation diverged");
    return x[0] * x[0];
  };
  GeneticAlgorithm::Options options = SmallRun();
  options.threads = 2;
  EXPECT_THROW(GeneticAlgorithm(options).Minimize(problem), std::runtime_error);
}

TEST(GeneticAlgorithm, StallStopEndsARunThatNoLongerImproves) {
  BoxProblem flat = ShiftedSphere();
  flat.cost = [](const double*) { return 1.0; };
  GeneticAlgorithm::Options options = SmallRun();
  options.stall_generations = 25;
  const MinimizeResult result = GeneticAlgorithm(options).Minimize(flat);
  EXPECT_EQ(result.iterations, 26);
  EXPECT_NE(result.termination.find("stalled"), std::string::npos);
}

TEST(GeneticAlgorithm, ReportsProgress) {
  GeneticAlgorithm::Options options = SmallRun();
  options.progress_interval = 100;
  std::vector<int> seen;
  options.progress = [&seen](int generation, double) { seen.push_back(generation); };
  GeneticAlgorithm(options).Minimize(ShiftedSphere());
  EXPECT_EQ(seen, (std::vector<int>{100, 200, 300, 400}));
}

TEST(GeneticAlgorithm, RejectsBadSettingsNamingTheValue) {
  GeneticAlgorithm::Options options;
  options.crossover_probability = 1.3;
  try {
    GeneticAlgorithm{options};
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "crossover probability must be in [0, 1], while a value of 1.3 was given");
  }
  options = {};
  options.population = 1;
  EXPECT_THROW(GeneticAlgorithm{options}, std::invalid_argument);
  options = {};
  options.generations = 0;
  EXPECT_THROW(GeneticAlgorithm{options}, std::invalid_argument);
}

// Two terms of a cost over x in [1e-3, 10] x [1e-4, 1] x [-1, 1]: (ln x0 - ln 0.2)^2 +
// (ln x1 - ln 0.003)^2 for the two variables that span decades, and (x2 - 0.3)^2.
double LogTerm(int block, const double* x) {
  return block == 0 ? std::pow(std::log(x[0] / 0.2), 2) + std::pow(std::log(x[1] / 0.003), 2)
                    : std::pow(x[2] - 0.3, 2);
}

TEST(GeneticAlgorithm, ALogScaleIsTheSameSearchAsTheCostDecodingItself) {
  // The same problem posed twice: with log_scale, the GA moves ln x0 and ln x1 and hands
  // the cost x; without, the box is in ln x0 and ln x1 and the cost takes their exp
  // itself. Same seed, same search, bit for bit.
  BoxProblem scaled;
  scaled.lower = {1e-3, 1e-4, -1.0};
  scaled.upper = {10.0, 1.0, 1.0};
  scaled.log_scale = {true, true, false};
  scaled.block_of = {0, 0, 1};
  scaled.block_cost = LogTerm;
  scaled.cost = [](const double* x) { return LogTerm(0, x) + LogTerm(1, x); };
  BoxProblem decoding = scaled;
  decoding.log_scale.clear();
  for (int j : {0, 1}) {
    decoding.lower[j] = std::log(scaled.lower[j]);
    decoding.upper[j] = std::log(scaled.upper[j]);
  }
  auto decode = [](const double* z) {
    return std::vector<double>{std::exp(z[0]), std::exp(z[1]), z[2]};
  };
  decoding.block_cost = [decode](int b, const double* z) { return LogTerm(b, decode(z).data()); };
  decoding.cost = [decode](const double* z) {
    const std::vector<double> x = decode(z);
    return LogTerm(0, x.data()) + LogTerm(1, x.data());
  };
  const MinimizeResult on_log = GeneticAlgorithm(SmallRun()).Minimize(scaled);
  const MinimizeResult decoded = GeneticAlgorithm(SmallRun()).Minimize(decoding);
  EXPECT_EQ(on_log.x, decode(decoded.x.data()));
  EXPECT_EQ(on_log.best_cost_history, decoded.best_cost_history);
  EXPECT_EQ(on_log.evaluations, decoded.evaluations);
  // And it finds the minimum: within 1e-2 in ln x (SmallRun's 400 generations).
  EXPECT_NEAR(std::log(on_log.x[0] / 0.2), 0.0, 1e-2);
  EXPECT_NEAR(std::log(on_log.x[1] / 0.003), 0.0, 1e-2);
  EXPECT_NEAR(on_log.x[2], 0.3, 1e-2);
}

TEST(GeneticAlgorithm, RejectsABadProblem) {
  BoxProblem problem = ShiftedSphere();
  problem.upper[1] = -6.0;
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  problem = ShiftedSphere();
  problem.cost = nullptr;
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  // A log scale for a variable whose box reaches zero or below, or for too few.
  problem = ShiftedSphere();
  problem.log_scale = {false, true, false};
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
  problem.lower[1] = 0.1;
  EXPECT_NO_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem));
  problem.log_scale = {false, true};
  EXPECT_THROW(GeneticAlgorithm(SmallRun()).Minimize(problem), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
