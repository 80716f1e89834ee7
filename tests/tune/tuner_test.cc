#include "frictune/tune/tuner.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_support.h"

namespace frictune {
namespace {

std::vector<TuneScenario> Scenarios(double duration) {
  return ScenariosFromJson(DefaultScenariosJson(duration), "defaults", SimulationConfig{});
}

std::vector<double> Start(const TuningObjective& objective) {
  return ReadVariables(objective.variables(), SimulationConfig{});
}

TunerOptions Small(const std::string& optimizer, std::int64_t budget) {
  TunerOptions options;
  options.optimizer = optimizer;
  options.budget = budget;
  options.population = 12;
  options.seed = 3;
  return options;
}

// The acceptance test on the nine default scenarios (2 s each): the tuned
// ANFTSM has a lower worst-case objective than the hand-chosen start, stays within the
// current limit, and converges sooner from the initial error on every scenario that has one.
TEST(Tuner, TunedAnftsmBeatsTheStartOnEveryDefaultScenario) {
  if (testing::kSanitized) GTEST_SKIP() << "full tunes are checked in the optimised build";
  const TuningObjective objective(Scenarios(2.0), DefaultVariables("anftsm"), {});
  const TuneResult r = Tuner(Small("ga+nlopt:LN_BOBYQA", 150)).Tune(objective, Start(objective));
  EXPECT_LT(r.after.objective, r.before.objective);
  EXPECT_LE(r.evaluations, 150);
  for (std::size_t i = 0; i < objective.scenarios().size(); ++i) {
    const TuneScenario& s = objective.scenarios()[i];
    const ScenarioOutcome& before = r.before.scenarios[i];
    const ScenarioOutcome& after = r.after.scenarios[i];
    ASSERT_FALSE(after.failed) << s.name << ": " << after.failure;
    EXPECT_LE(after.metrics.max_abs_current, s.config.control.current_limit) << s.name;
    if (s.config.scenario.initial_angle == 0.0) continue;
    ASSERT_TRUE(after.metrics.convergence_time.has_value()) << s.name;
    EXPECT_LT(*after.metrics.convergence_time,
              before.metrics.convergence_time.value_or(s.config.scenario.duration))
        << s.name;
  }
}

// Same seed, same gains, bit for bit, whatever the thread count (the GA draws its random
// numbers on one thread; each scenario's run is deterministic).
TEST(Tuner, TheSameSeedGivesTheSameGainsForAnyThreadCount) {
  const double duration = testing::kSanitized ? 0.3 : 1.0;
  std::vector<TuneScenario> two = Scenarios(duration);
  two.erase(two.begin(), two.begin() + 3);
  two.resize(2);
  const TuningObjective objective(two, DefaultVariables("anftsm"), {});
  std::vector<double> gains[2];
  for (int threads : {1, 2}) {
    TunerOptions options = Small("ga", testing::kSanitized ? 24 : 60);
    options.threads = threads;
    gains[threads - 1] = Tuner(options).Tune(objective, Start(objective)).tuned;
  }
  EXPECT_EQ(gains[0], gains[1]);
  TunerOptions other = Small("ga", testing::kSanitized ? 24 : 60);
  other.seed = 4;
  EXPECT_NE(Tuner(other).Tune(objective, Start(objective)).tuned, gains[0]);
}

// NLopt alone, from the start gains, lowers the objective within its budget.
TEST(Tuner, NloptFromTheStartLowersTheObjective) {
  std::vector<TuneScenario> one = Scenarios(testing::kSanitized ? 0.5 : 1.5);
  one.erase(one.begin(), one.begin() + 4);
  one.resize(1);
  const TuningObjective objective(one, DefaultVariables("anftsm"), {});
  const TuneResult r =
      Tuner(Small("nlopt:LN_BOBYQA", testing::kSanitized ? 12 : 60)).Tune(objective, Start(objective));
  EXPECT_LT(r.after.objective, r.before.objective);
  EXPECT_LE(r.evaluations, testing::kSanitized ? 12 : 60);
  EXPECT_NE(r.termination.find("nlopt:LN_BOBYQA"), std::string::npos) << r.termination;
}

// The history the report draws is the search's best objective: for ga+nlopt the GA's
// generations, then NLopt's evaluations, ending at the objective of the tuned gains,
// which Tune evaluates again on its own.
TEST(Tuner, TheObjectiveHistoryEndsAtTheTunedGainsObjective) {
  std::vector<TuneScenario> one = Scenarios(testing::kSanitized ? 0.3 : 1.0);
  one.erase(one.begin(), one.begin() + 4);
  one.resize(1);
  const TuningObjective objective(one, DefaultVariables("anftsm"), {});
  const TuneResult r = Tuner(Small("ga+nlopt:LN_BOBYQA", 40)).Tune(objective, Start(objective));
  ASSERT_LT(r.after.objective, r.before.objective) << r.termination;
  ASSERT_GE(r.objective_history.size(), 3u);
  EXPECT_NEAR(r.objective_history.back(), r.after.objective, 1e-9 * r.after.objective);
  EXPECT_GE(r.objective_history.front(), r.objective_history.back());
}

// A box where a third of the candidates are rejected by the ANFTSM's constructor
// (a1 <= a2): the tune completes and returns gains the constructor accepts.
TEST(Tuner, RejectedCandidatesAreSurvived) {
  std::vector<TuneScenario> one = Scenarios(testing::kSanitized ? 0.3 : 1.0);
  one.resize(1);
  const TuningObjective objective(one, ParseVariables("a1,a2,k", "anftsm"), {});
  const TuneResult r = Tuner(Small("ga", 36)).Tune(objective, Start(objective));
  EXPECT_FALSE(r.after.scenarios[0].failed);
  EXPECT_GT(r.tuned[0], r.tuned[1]);
}

TEST(Tuner, AnImpossibleRequirementIsReportedByName) {
  std::vector<TuneScenario> one = Scenarios(testing::kSanitized ? 0.5 : 1.5);
  one.erase(one.begin(), one.begin() + 3);
  one.resize(1);
  ObjectiveSettings settings;
  settings.requirements.convergence_time = 1e-3;  // from 30 mrad: impossible at 3 A
  const TuningObjective objective(one, DefaultVariables("anftsm"), settings);
  const TuneResult r = Tuner(Small("ga", 24)).Tune(objective, Start(objective));
  ASSERT_EQ(r.unmet.size(), 1u);
  EXPECT_EQ(r.unmet[0].rfind("convergence_time <= 0.001 s", 0), 0u) << r.unmet[0];
}

TEST(Tuner, RejectsBadOptionsNamingThem) {
  const auto message = [](const TunerOptions& options) {
    try {
      Tuner{options};
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  TunerOptions options;
  options.optimizer = "pso";
  EXPECT_NE(message(options).find("'pso'"), std::string::npos);
  options.optimizer = "ga+nlopt:LN_BOBYQUA";
  EXPECT_NE(message(options).find("LN_BOBYQUA"), std::string::npos);
  options.optimizer = "ga";
  options.budget = 3;
  EXPECT_NE(message(options).find("budget"), std::string::npos);
}

// The budget is a hard cap on the search's evaluations, so a budget that cannot hold the
// GA's first generation (all of the budget for ga, llround(0.7 budget) for ga+nlopt) is
// refused with the smallest one that can: 24, 100, and 34 = the least b with
// llround(0.7 b) >= 24. The smallest budget runs within itself.
TEST(Tuner, ABudgetBelowOneGenerationIsRefusedWithTheSmallestThatHoldsOne) {
  const auto message = [](const std::string& optimizer, std::int64_t budget, int population) {
    TunerOptions options;
    options.optimizer = optimizer;
    options.budget = budget;
    options.population = population;
    try {
      Tuner{options};
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("ga", 10, 24),
            "budget 10 leaves the GA 10 evaluations, fewer than one generation of its population "
            "of 24; give a budget of at least 24 or a smaller population");
  EXPECT_NE(message("ga", 10, 100).find("at least 100 or"), std::string::npos);
  EXPECT_NE(message("ga+nlopt:LN_BOBYQA", 10, 24).find("leaves the GA 7 evaluations"),
            std::string::npos);
  EXPECT_NE(message("ga+nlopt:LN_BOBYQA", 33, 24).find("at least 34 or"), std::string::npos);
  EXPECT_EQ(message("ga", 24, 24), "accepted");
  EXPECT_EQ(message("ga+nlopt:LN_BOBYQA", 34, 24), "accepted");
  EXPECT_EQ(message("nlopt:LN_BOBYQA", 10, 100), "accepted");  // no GA, no generation

  std::vector<TuneScenario> one = Scenarios(0.3);
  one.resize(1);
  const TuningObjective objective(one, DefaultVariables("anftsm"), {});
  TunerOptions smallest;
  smallest.optimizer = "ga+nlopt:LN_BOBYQA";
  smallest.budget = 34;
  const TuneResult r = Tuner(smallest).Tune(objective, Start(objective));
  EXPECT_LE(r.evaluations, 34);
}

}  // namespace
}  // namespace frictune
