#include "frictune/tune/variables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

TEST(TunedVariables, TheAnftsmDefaultsAreTheFiveGainsOfTheIssue) {
  const std::vector<TunedVariable> variables = DefaultVariables("anftsm");
  ASSERT_EQ(variables.size(), 5u);
  const char* names[] = {"k", "k1", "k2", "gamma", "delta"};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(variables[i].name, names[i]);
  EXPECT_EQ(variables[4].key, "anftsm.boundary_layer");
  EXPECT_EQ(ControllerVariables("anftsm").size(), 8u);  // + a1, a2, eta
}

TEST(TunedVariables, LogVariablesSearchDecadesEvenly) {
  const TunedVariable gamma = DefaultVariables("anftsm")[3];
  ASSERT_TRUE(gamma.log);
  EXPECT_DOUBLE_EQ(gamma.ToSearch(1e4), 4.0);
  EXPECT_NEAR(gamma.FromSearch(gamma.ToSearch(123.0)), 123.0, 1e-9);
  const TunedVariable a2 = ControllerVariables("anftsm")[6];
  EXPECT_FALSE(a2.log);
  EXPECT_EQ(a2.ToSearch(1.5), 1.5);
}

TEST(TunedVariables, ParsesNamesAndAnyNumericKeyWithBounds) {
  const std::vector<TunedVariable> v =
      ParseVariables("k,gamma,plant.arm_inertia:0.05:0.5,anftsm.eta:0.01:1:log", "anftsm");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[1].key, "anftsm.gamma");
  EXPECT_EQ(v[2].key, "plant.arm_inertia");
  EXPECT_EQ(v[2].lower, 0.05);
  EXPECT_FALSE(v[2].log);
  EXPECT_TRUE(v[3].log);
}

TEST(TunedVariables, RejectsBadItemsNamingThem) {
  const auto message = [](const std::string& list) {
    try {
      ParseVariables(list, "pid");
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message("kp,gamma").find("'gamma'"), std::string::npos);
  EXPECT_NE(message("plant.nonsense:0:1").find("plant.nonsense"), std::string::npos);
  EXPECT_NE(message("controller.kind:0:1").find("not a real-valued"), std::string::npos);
  EXPECT_NE(message("pid.kp:0:100:log").find("lower > 0"), std::string::npos);
  EXPECT_NE(message("kp,kp").find("twice"), std::string::npos);
  // Another controller's gain would change nothing of a pid run.
  EXPECT_EQ(message("anftsm.k:1:100"),
            "tuned variable anftsm.k is a gain of anftsm, while the controller tuned is pid: it "
            "would change nothing");
  EXPECT_THROW(DefaultVariables("lqr"), std::invalid_argument);
}

TEST(TunedVariables, ReadClampsIntoTheBoxAndWriteSetsTheKeys) {
  SimulationConfig config;
  config.anftsm.gamma = 1e9;  // above the box
  const std::vector<TunedVariable> v = DefaultVariables("anftsm");
  const std::vector<double> values = ReadVariables(v, config);
  EXPECT_EQ(values[0], config.anftsm.k);
  EXPECT_EQ(values[3], 1e7);
  WriteVariables(v, {1, 2, 3, 4, 0.01}, &config);
  EXPECT_EQ(config.anftsm.k1, 2.0);
  EXPECT_EQ(config.anftsm.switching.boundary_layer, 0.01);
}

}  // namespace
}  // namespace frictune
