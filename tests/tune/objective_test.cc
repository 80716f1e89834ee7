#include "frictune/tune/objective.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

// Two short scenarios: 0.5 kg and 1.5 kg from a 30 mrad error.
std::vector<TuneScenario> TwoScenarios(double duration = 1.5) {
  const nlohmann::json list = {
      {{"name", "light"},
       {"set", {{"plant", {{"payload", 0.5}}},
                {"scenario", {{"duration", duration}, {"initial_angle", 0.03}}}}}},
      {{"name", "heavy"},
       {"weight", 2.0},
       {"set", {{"plant", {{"payload", 1.5}}},
                {"scenario", {{"duration", duration}, {"initial_angle", 0.03}}}}}}};
  return ScenariosFromJson(list, "test", SimulationConfig{});
}

std::vector<double> PaperGains() { return ReadVariables(DefaultVariables("anftsm"), SimulationConfig{}); }

// The metrics-only run gives what the full Simulate gives, and the cost is the documented
// weighted sum of them.
TEST(TuningObjective, ScoresEachScenarioFromTheSameMetricsAsSimulate) {
  const TuningObjective objective(TwoScenarios(), DefaultVariables("anftsm"), {});
  const Evaluation e = objective.Evaluate(PaperGains());
  for (int i = 0; i < 2; ++i) {
    const SimulationResult full = Simulate(objective.scenarios()[i].config);
    const ScenarioOutcome& o = e.scenarios[i];
    ASSERT_FALSE(o.failed) << o.failure;
    EXPECT_EQ(o.metrics.iae, full.metrics.iae);
    EXPECT_EQ(o.metrics.itae, full.metrics.itae);
    EXPECT_EQ(o.metrics.chattering, full.metrics.chattering);
    EXPECT_EQ(o.metrics.convergence_time, full.metrics.convergence_time);
    int saturated = 0;
    for (const TrajectorySample& p : full.trajectory) saturated += std::abs(p.current) >= 3.0;
    EXPECT_DOUBLE_EQ(o.saturation, static_cast<double>(saturated) / full.trajectory.size());
    const double tc = full.metrics.convergence_time.value_or(1.5);
    EXPECT_NEAR(o.cost, tc + 10 * full.metrics.itae + 0.01 * full.metrics.chattering +
                            2 * o.saturation, 1e-12);
  }
}

// A target convergence time adds |T_c - target| times its weight, and nothing without one.
TEST(TuningObjective, ATargetConvergenceTimeAddsTheDistanceToIt) {
  const TuningObjective plain(TwoScenarios(), DefaultVariables("anftsm"), {});
  const ScenarioOutcome untargeted = plain.Evaluate(PaperGains()).scenarios[0];
  ASSERT_TRUE(untargeted.metrics.convergence_time.has_value());
  std::vector<TuneScenario> targeted = TwoScenarios();
  targeted[0].target_convergence_time = *untargeted.metrics.convergence_time + 0.25;
  ObjectiveSettings settings;
  settings.weights.convergence_target = 4.0;
  const TuningObjective objective(targeted, DefaultVariables("anftsm"), settings);
  const Evaluation e = objective.Evaluate(PaperGains());
  EXPECT_NEAR(e.scenarios[0].cost, untargeted.cost + 4.0 * 0.25, 1e-12);
  EXPECT_EQ(e.scenarios[1].cost, plain.Evaluate(PaperGains()).scenarios[1].cost);
}

TEST(TuningObjective, WorstCaseIsTheLargestWeightedCostAndMeanTheWeightedMean) {
  ObjectiveSettings mean;
  mean.combine = "mean";
  const TuningObjective worst_objective(TwoScenarios(), DefaultVariables("anftsm"), {});
  const TuningObjective mean_objective(TwoScenarios(), DefaultVariables("anftsm"), mean);
  const Evaluation worst = worst_objective.Evaluate(PaperGains());
  const Evaluation average = mean_objective.Evaluate(PaperGains());
  const double light = worst.scenarios[0].cost, heavy = worst.scenarios[1].cost;
  EXPECT_EQ(worst.objective, std::max(light, 2 * heavy));
  EXPECT_NEAR(average.objective, (light + 2 * heavy) / 3, 1e-12);
}

TEST(TuningObjective, TheResultDoesNotDependOnTheThreadCount) {
  const TuningObjective objective(TwoScenarios(), DefaultVariables("anftsm"), {});
  const Evaluation one = objective.Evaluate(PaperGains(), 1);
  const Evaluation two = objective.Evaluate(PaperGains(), 2);
  EXPECT_EQ(one.objective, two.objective);
  EXPECT_EQ(one.scenarios[1].metrics.iae, two.scenarios[1].metrics.iae);
}

// Gains the controller's constructor rejects (a1 <= a2; NaN) cost the finite failure cost
// and say why; nothing throws.
TEST(TuningObjective, ARejectedCandidateCostsTheFailureCost) {
  const std::vector<TunedVariable> v = ParseVariables("a1,a2,k", "anftsm");
  const TuningObjective objective(TwoScenarios(), v, {});
  for (const std::vector<double>& gains :
       {std::vector<double>{1.3, 1.6, 5.0}, std::vector<double>{2.0, 1.5, std::nan("")}}) {
    const Evaluation e = objective.Evaluate(gains);
    EXPECT_EQ(e.objective, 2e3);  // the heavy scenario, weight 2, fails too
    ASSERT_TRUE(e.scenarios[0].failed);
    EXPECT_NE(e.scenarios[0].failure.find("rejected: anftsm."), std::string::npos)
        << e.scenarios[0].failure;
  }
}

// A loop made unstable: PID at 20 ms with a derivative gain far too high for the sample
// rate and a current limit loose enough to throw the arm about. The run stops once |e|
// passes 1 rad and costs the failure cost.
TEST(TuningObjective, ADivergingRunIsStoppedAndPenalised) {
  SimulationConfig base;
  base.controller = "pid";
  base.control.sample_time = 0.02;
  base.control.substeps = 20;  // RK4 steps of 1 ms, as at the default rate
  base.control.current_limit = 100.0;
  std::vector<TuneScenario> scenarios = ScenariosFromJson(
      {{{"name", "unstable"}, {"set", {{"scenario", {{"duration", 5.0}, {"initial_angle", 0.03}}}}}}},
      "test", base);
  const TuningObjective objective(scenarios, ParseVariables("kd", "pid"), {});
  const Evaluation stable = objective.Evaluate({40.0});
  EXPECT_FALSE(stable.scenarios[0].failed) << stable.scenarios[0].failure;
  const Evaluation unstable = objective.Evaluate({2000.0});
  ASSERT_TRUE(unstable.scenarios[0].failed);
  EXPECT_NE(unstable.scenarios[0].failure.find("diverged"), std::string::npos)
      << unstable.scenarios[0].failure;
  EXPECT_EQ(unstable.objective, 1e3);
}

TEST(TuningObjective, AnImpossibleRequirementIsNamedWithItsWorstScenario) {
  ObjectiveSettings settings;
  settings.requirements.convergence_time = 1e-3;
  settings.requirements.max_abs_current = 100.0;  // met everywhere
  const TuningObjective objective(TwoScenarios(), DefaultVariables("anftsm"), settings);
  const Evaluation e = objective.Evaluate(PaperGains());
  const std::vector<std::string> unmet = objective.UnmetRequirements(e);
  ASSERT_EQ(unmet.size(), 1u);
  EXPECT_EQ(unmet[0].rfind("convergence_time <= 0.001 s", 0), 0u) << unmet[0];
  EXPECT_EQ(e.scenarios[0].violated, std::vector<std::string>{"convergence_time"});
  // The penalty: 10 * (1 + relative excess) on top of the unconstrained cost.
  const TuningObjective free(TwoScenarios(), DefaultVariables("anftsm"), {});
  const ScenarioOutcome plain = free.Evaluate(PaperGains()).scenarios[0];
  const double tc = *plain.metrics.convergence_time;
  EXPECT_NEAR(e.scenarios[0].cost, plain.cost + 10 * (1 + (tc - 1e-3) / 1e-3), 1e-9);
}

TEST(TuningObjective, RejectsBadSettingsAndScenariosNamingThem) {
  ObjectiveSettings settings;
  settings.combine = "median";
  EXPECT_THROW(TuningObjective(TwoScenarios(), DefaultVariables("anftsm"), settings),
               std::invalid_argument);
  std::vector<TuneScenario> broken = TwoScenarios();
  broken[1].config.scenario.duration = -1;
  try {
    TuningObjective(broken, DefaultVariables("anftsm"), {});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'heavy'"), std::string::npos) << error.what();
  }
  ObjectiveSettings read;
  EXPECT_THROW(ApplyObjectiveJson({{"weights", {{"overshoot", 1}}}}, "f.json", &read),
               std::invalid_argument);
  ApplyObjectiveJson({{"combine", "mean"}, {"requirements", {{"chattering", 5}}}}, "f.json", &read);
  EXPECT_EQ(read.combine, "mean");
  EXPECT_EQ(read.requirements.chattering, 5.0);
}

}  // namespace
}  // namespace frictune
