// End-to-end tests of frictune tune: exit codes, messages, the JSON keys of the contract,
// and the written configuration reproducing the reported metrics under simulate.

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::ReadJson;
using testing::TempPath;
using testing::CommandResult;

// Two short scenarios keep the end-to-end runs quick.
std::string ScenarioFile() {
  const std::string path = TempPath("scenarios.json");
  std::ofstream(path) << R"({"combine": "worst", "scenarios": [
    {"name": "light", "set": {"plant": {"payload": 0.5}, "scenario": {"duration": 1.0, "initial_angle": 0.03}}},
    {"name": "heavy", "set": {"plant": {"payload": 1.5}, "scenario": {"duration": 1.0, "initial_angle": 0.03}}}]})";
  return path;
}

TEST(TuneCli, HelpTeachesWithAnExample) {
  const CommandResult help = testing::Frictune("tune --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Example"), std::string::npos);
  EXPECT_NE(help.output.find("--optimizer"), std::string::npos);
}

// --help shows the real ranges of the budget and the population.
TEST(TuneCli, HelpShowsTheRangesOfBudgetAndPopulation) {
  const CommandResult help = testing::Frictune("tune --help");
  EXPECT_NE(help.output.find("--budget INT:in [10, 9223372036854775807]=1200"), std::string::npos)
      << help.output;
  EXPECT_NE(help.output.find("--population INT:in [4, 2147483647]=24"), std::string::npos)
      << help.output;
}

// The budget is never overrun: one the GA's first generation does not fit in is a usage
// error naming --budget and the smallest budget that fits, and no tune runs.
TEST(TuneCli, ABudgetTooSmallForOneGenerationIsAUsageError) {
  const std::pair<const char*, const char*> cases[] = {
      {"--budget 10 --duration 1", "at least 24 or a smaller population"},
      {"--budget 10 --population 100", "at least 100 or a smaller population"},
      {"--optimizer ga+nlopt:LN_BOBYQA --budget 10", "leaves the GA 7 evaluations"},
  };
  for (const auto& [arguments, expected] : cases) {
    const CommandResult run = testing::Frictune(std::string("tune ") + arguments);
    EXPECT_EQ(run.exit_code, 2) << arguments << "\n" << run.output;
    EXPECT_NE(run.output.find("--budget: budget 10 leaves the GA"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("tuned"), std::string::npos) << run.output;
  }
}

TEST(TuneCli, TheWrittenConfigurationReproducesTheReportedMetrics) {
  const std::string json_path = TempPath("tune.json"), tuned_path = TempPath("tuned.json");
  const CommandResult run = testing::Frictune(
      "tune --scenarios " + ScenarioFile() + " --budget " + (testing::kSanitized ? "12" : "48") +
      " --population 12 --seed 5 --json " + json_path + " -o " + tuned_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("before"), std::string::npos);
  const nlohmann::json tune = ReadJson(json_path);
  for (const char* key : {"k", "k1", "k2", "gamma", "delta"}) {
    EXPECT_TRUE(tune["gains"].contains(key)) << key;
  }
  EXPECT_LE(tune["objective_after"].get<double>(), tune["objective_before"].get<double>());
  const nlohmann::json written = ReadJson(tuned_path);
  EXPECT_EQ(written["anftsm"]["gamma"], tune["gains"]["gamma"]);

  for (const nlohmann::json& scenario : tune["scenarios"]) {
    std::string sets;
    for (const auto& assignment : scenario["set"]) sets += " --set " + assignment.get<std::string>();
    const std::string sim_path = TempPath("sim.json");
    const CommandResult sim =
        testing::Frictune("simulate --config " + tuned_path + sets + " --json " + sim_path);
    ASSERT_EQ(sim.exit_code, 0) << sim.output;
    const nlohmann::json simulated = ReadJson(sim_path);
    const nlohmann::json& after = scenario["after"]["metrics"];
    for (const char* key : {"iae", "itae", "max_abs_current", "chattering"}) {
      EXPECT_DOUBLE_EQ(simulated["metrics"][key].get<double>(), after[key].get<double>()) << key;
    }
    EXPECT_EQ(simulated["metrics"]["convergence_time"], after["convergence_time"]);
    // The response the tune JSON carries for its report is the one simulate gives.
    EXPECT_EQ(simulated["trajectory"], scenario["after"]["trajectory"]);
  }
}

TEST(TuneCli, AnImpossibleRequirementFailsNamingIt) {
  const CommandResult run = testing::Frictune("tune --scenarios " + ScenarioFile() +
                                              " --budget 12 --population 6 --require convergence_time=0.001");
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("requirement cannot be met: convergence_time <= 0.001 s"),
            std::string::npos)
      << run.output;
}

TEST(TuneCli, BadValuesAreUsageErrorsNamingOptionAndValue) {
  const CommandResult optimizer = testing::Frictune("tune --optimizer nlopt:LN_NOPE");
  EXPECT_EQ(optimizer.exit_code, 2);
  EXPECT_NE(optimizer.output.find("--optimizer"), std::string::npos) << optimizer.output;
  EXPECT_NE(optimizer.output.find("LN_NOPE"), std::string::npos) << optimizer.output;
  const CommandResult variables = testing::Frictune("tune --controller pid --variables kp,gamma");
  EXPECT_EQ(variables.exit_code, 2);
  EXPECT_NE(variables.output.find("'gamma'"), std::string::npos) << variables.output;
  const CommandResult budget = testing::Frictune("tune --budget 3");
  EXPECT_EQ(budget.exit_code, 2);
  EXPECT_NE(budget.output.find("--budget"), std::string::npos) << budget.output;
  EXPECT_NE(budget.output.find("3"), std::string::npos) << budget.output;
  const CommandResult requirement = testing::Frictune("tune --require overshoot=3");
  EXPECT_EQ(requirement.exit_code, 2);
  EXPECT_NE(requirement.output.find("overshoot"), std::string::npos) << requirement.output;
  // A --duration the scenario file would not read is refused, not ignored.
  const CommandResult duration = testing::Frictune(
      "tune --duration 2 --scenarios " + testing::SourcePath("data/tune_scenarios.json"));
  EXPECT_EQ(duration.exit_code, 2);
  EXPECT_NE(duration.output.find("--duration: applies to the default scenarios"),
            std::string::npos)
      << duration.output;
  // The option is named once, then the value given.
  EXPECT_EQ(requirement.output.rfind("error: --require: 'overshoot=3': ", 0), 0u)
      << requirement.output;
}

}  // namespace
}  // namespace frictune
