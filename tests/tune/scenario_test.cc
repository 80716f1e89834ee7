#include "frictune/tune/scenario.h"
#include "frictune/tune/scenario_file.h"

#include <fstream>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "frictune/tune/objective.h"
#include "test_support.h"

namespace frictune {
namespace {

TEST(TuneScenarios, TheDefaultsCoverPayloadsStartsModelErrorAndADisturbance) {
  const std::vector<TuneScenario> s =
      ScenariosFromJson(DefaultScenariosJson(3.0), "defaults", SimulationConfig{});
  ASSERT_EQ(s.size(), 9u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(s[i].config.plant.payload, 0.5 * (i % 3 + 1)) << s[i].name;
    EXPECT_EQ(s[i].config.scenario.initial_angle, i < 3 ? 0.0 : 0.03) << s[i].name;
    EXPECT_EQ(s[i].config.scenario.duration, 3.0);
  }
  EXPECT_EQ(s[8].config.disturbance.kind, "sum");
  EXPECT_EQ(s[8].config.disturbance.step_time, 1.5);
  // The identified scenario compensates with something other than the plant's model;
  // the ripple scenario's plant has a ripple that its compensation (Table 2) leaves out.
  const JointFriction table2;
  for (int i = 0; i < 9; ++i) {
    for (const double v : {-0.05, 0.05}) {
      EXPECT_EQ(s[i].config.plant_friction.Torque(0.0, v) == table2.Torque(0.0, v), i != 7)
          << s[i].name;
      EXPECT_EQ(s[i].config.compensation_friction.Torque(0.0, v) == table2.Torque(0.0, v), i != 6)
          << s[i].name;
    }
  }
  EXPECT_NEAR(s[7].config.plant_friction.Torque(0.0, 0.05) - table2.Torque(0.0, 0.05), 0.3, 1e-12);
}

// The fit is as wrong as 0.5 N*m of noise on 20 samples leaves it: off the truth, but by
// a fraction of the friction (Table 2's is 6.0 to 7.5 N*m at these speeds).
TEST(TuneScenarios, TheIdentifiedCompensationIsNearButNotTheTruth) {
  const JointFriction plant;
  const JointFriction fit = IdentifyCompensation(plant, IdentifiedCompensation{});
  double largest = 0.0;
  for (const double v : {-0.5, -0.1, -0.02, 0.02, 0.1, 0.5}) {
    largest = std::max(largest, std::abs(fit.Torque(0.0, v) - plant.Torque(0.0, v)));
  }
  EXPECT_GT(largest, 0.01);
  EXPECT_LT(largest, 1.5);
  IdentifiedCompensation exact;
  exact.noise_sd = 0.0;
  const JointFriction truth = IdentifyCompensation(plant, exact);
  EXPECT_NEAR(truth.Torque(0.0, 0.1), plant.Torque(0.0, 0.1), 1e-6);
}

// A plant with a position ripple compensated by an identification: the fit is the base
// model alone, so the ripple stays uncompensated, as after fitting the paper's model.
TEST(TuneScenarios, APlantWithAnEffectIsCompensatedByTheBaseModelFit) {
  JointFriction plant;
  plant.model.model = FrictionModel(ParseEffectList("position-ripple:harmonics=1"));
  plant.model.params.insert(plant.model.params.end(), {0.4, 0.5, 0.0});
  IdentifiedCompensation exact;
  exact.noise_sd = 0.0;
  const JointFriction fit = IdentifyCompensation(plant, exact);
  EXPECT_TRUE(fit.model.model.IsBase());
  EXPECT_EQ(fit.model.params.size(), 8u);
  EXPECT_GT(std::abs(fit.Torque(0.1, 0.3) - plant.Torque(0.1, 0.3)), 0.05);
}

// data/tune_scenarios.json is the built-in default, scenarios and objective settings alike.
TEST(TuneScenarios, TheShippedFileIsTheDefault) {
  std::ifstream file(testing::SourcePath("data/tune_scenarios.json"));
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_EQ(json["scenarios"], DefaultScenariosJson(4.0));
  ObjectiveSettings read;
  read.combine = "mean";
  read.weights.itae = 0.0;
  ApplyObjectiveJson(json, "data/tune_scenarios.json", &read);
  const ObjectiveSettings defaults;
  EXPECT_EQ(read.combine, defaults.combine);
  EXPECT_EQ(read.weights.convergence_time, defaults.weights.convergence_time);
  EXPECT_EQ(read.weights.itae, defaults.weights.itae);
  EXPECT_EQ(read.weights.chattering, defaults.weights.chattering);
  EXPECT_EQ(read.weights.saturation, defaults.weights.saturation);
  EXPECT_EQ(read.weights.convergence_target, defaults.weights.convergence_target);
  EXPECT_EQ(read.requirements.penalty, defaults.requirements.penalty);
}

TEST(TuneScenarios, AFileNamesTheBadScenarioAndKey) {
  const auto message = [](const nlohmann::json& list) {
    try {
      ScenariosFromJson(list, "s.json", SimulationConfig{});
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  const std::string unknown =
      message(nlohmann::json::parse(R"([{"name": "heavy", "set": {"plant": {"payloat": 2}}}])"));
  EXPECT_NE(unknown.find("s.json"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("heavy"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("plant.payloat"), std::string::npos) << unknown;
  EXPECT_NE(message(nlohmann::json::parse(R"([{"name": "w", "weight": -1}])")).find("weight"),
            std::string::npos);
  EXPECT_NE(message(nlohmann::json::parse(R"([{"name": "x", "colour": 1}])")).find("colour"),
            std::string::npos);
  EXPECT_NE(message(nlohmann::json::array()).find("non-empty"), std::string::npos);
  // A scenario that ran another controller would not see the gains tuned.
  EXPECT_NE(message(nlohmann::json::parse(R"([{"name": "a", "set": {"controller": {"kind": "pid"}}}])"))
                .find("s.json: scenario 'a': sets controller.kind, which --controller decides"),
            std::string::npos);
}

// Found by fuzz_tune_scenarios: a name that is not a string escaped as a JSON type error.
TEST(TuneScenarios, ANameThatIsNotAStringIsRefused) {
  try {
    ScenariosFromJson(nlohmann::json::parse(R"([{"name": {"speeds": "log:0.05:2:6"}}])"), "s.json",
                      SimulationConfig{});
    FAIL() << "a scenario named by an object was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_EQ(what.rfind("s.json: scenario 1", 0), 0u) << what;
    EXPECT_NE(what.find("name must be a string"), std::string::npos) << what;
  }
}

// The file reader takes the objective's settings and the scenarios from one object, and
// says when the list is missing.
TEST(TuneScenarios, AScenarioFileHoldsSettingsAndScenarios) {
  const ScenarioFile file = ScenarioFileFromJson(
      nlohmann::json::parse(R"({"combine": "mean", "scenarios": [{"name": "a", "weight": 2}]})"),
      "f.json", SimulationConfig{});
  EXPECT_EQ(file.settings.combine, "mean");
  ASSERT_EQ(file.scenarios.size(), 1u);
  EXPECT_EQ(file.scenarios[0].weight, 2.0);
  EXPECT_THROW(ScenarioFileFromJson(nlohmann::json::parse(R"({"combine": "mean"})"), "f.json",
                                    SimulationConfig{}),
               std::invalid_argument);
}

// A compensation sweep of more speeds than kMaxCompensationSpeeds is refused before it is
// generated and fitted, naming the count.
TEST(TuneScenarios, AnOversizedCompensationSweepIsRefused) {
  SimulationConfig base;
  ResolveFriction(&base);
  IdentifiedCompensation how;
  how.speeds = "log:0.02:5:1001";  // 2002 speeds, both directions
  try {
    IdentifyCompensation(base.plant_friction, how);
    FAIL() << "a sweep of 2002 speeds was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("gives 2002 speeds"), std::string::npos) << error.what();
  }
  how.speeds = "log:0.02:5:1000";  // exactly the limit
  EXPECT_NO_THROW(IdentifyCompensation(base.plant_friction, how));
}

}  // namespace
}  // namespace frictune
