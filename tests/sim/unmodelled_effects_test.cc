// friction.unmodelled_effects: effects in the plant's friction that the "model"
// compensation leaves out, their default sizes taken from the commanded motion.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "frictune/friction/stribeck.h"
#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"

namespace frictune {
namespace {

SimulationConfig WithUnmodelled(const std::string& effects) {
  SimulationConfig config;
  ApplyConfigOverride("friction.unmodelled_effects=" + effects, &config);
  ResolveFriction(&config);
  return config;
}

double ParameterOf(const JointFriction& friction, const std::string& name) {
  const std::vector<std::string> names = friction.model.model.ParameterNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return friction.model.params[i];
  }
  ADD_FAILURE() << "no parameter " << name;
  return std::nan("");
}

// The plant carries the ripple on top of Table 2; the compensation is Table 2 alone, so
// the two differ by exactly a sin(2 pi x / P) + b cos(2 pi x / P).
TEST(UnmodelledEffects, ThePlantHasThemAndTheModelCompensationDoesNot) {
  const SimulationConfig config =
      WithUnmodelled("position-ripple:harmonics=1,ripple_period=0.02,ripple_a1=0.5,ripple_b1=0.3");
  const JointFriction table2;
  EXPECT_EQ(config.plant_friction.model.model.EffectNames(),
            std::vector<std::string>{"position-ripple"});
  EXPECT_TRUE(config.compensation_friction.model.model.IsBase());
  for (const double x : {0.0, 0.003, 0.011, -0.05}) {
    for (const double v : {-0.3, 0.05, 0.4}) {
      const double ripple = 0.5 * std::sin(2.0 * M_PI * x / 0.02) + 0.3 * std::cos(2.0 * M_PI * x / 0.02);
      EXPECT_NEAR(config.plant_friction.Torque(x, v) - config.compensation_friction.Torque(x, v),
                  ripple, 1e-12)
          << "x " << x << ", v " << v;
      EXPECT_EQ(config.compensation_friction.Torque(x, v), table2.Torque(x, v));
    }
  }
  // "on" is "model", without the effects; "off" stays off.
  SimulationConfig on = config;
  ApplyConfigOverride("friction.compensation=on", &on);
  ResolveFriction(&on);
  EXPECT_TRUE(on.compensation_friction.model.model.IsBase());
  SimulationConfig off = config;
  ApplyConfigOverride("friction.compensation=off", &off);
  ResolveFriction(&off);
  EXPECT_FALSE(off.compensation_friction.enabled);
  // Written back and read again, the setting gives the same plant.
  SimulationConfig again;
  ApplyConfigJson(ConfigToJson(config), "written", &again);
  ResolveFriction(&again);
  EXPECT_EQ(again.plant_friction.model.params, config.plant_friction.model.params);
}

// Parameters not given take generate's default sizes for the commanded motion: 0.1 sin t
// over 10 s spans 0.2 rad (the ripple period a tenth of it), peaks at 0.1 rad/s (the
// quadratic drag adds a tenth at that speed) and the payload sets the load coefficient.
TEST(UnmodelledEffects, DefaultSizesFollowTheCommandedMotion) {
  SimulationConfig config;
  ApplyConfigOverride("plant.payload=1.5", &config);
  ApplyConfigOverride(
      "friction.unmodelled_effects=position-ripple:harmonics=1;quadratic-viscous;load-dependent",
      &config);
  ResolveFriction(&config);
  const JointFriction& plant = config.plant_friction;
  const StribeckParameters p = StribeckParameters::PaperTable2();
  using S = StribeckParameters;
  const double fc_bar = 0.5 * (p.values[S::kFcPos] + p.values[S::kFcNeg]);
  const double fs_bar = 0.5 * (p.values[S::kFsPos] + p.values[S::kFsNeg]);
  // 1,001 samples of sin over [0, 10]: the peaks are missed by at most 1 - cos(0.005).
  EXPECT_NEAR(ParameterOf(plant, "ripple_period"), 0.02, 0.02 * 2e-5);
  EXPECT_NEAR(ParameterOf(plant, "ripple_a1"), 0.05 * fc_bar, 1e-12);
  EXPECT_NEAR(ParameterOf(plant, "ripple_b1"), 0.03 * fc_bar, 1e-12);
  const double v = 0.1;
  EXPECT_NEAR(ParameterOf(plant, "cq_pos"),
              0.1 * (p.values[S::kFcPos] + p.values[S::kSigmaPos] * v) / (v * v), 1e-9);
  EXPECT_NEAR(ParameterOf(plant, "cq_neg"),
              0.1 * (p.values[S::kFcNeg] + p.values[S::kSigmaNeg] * v) / (v * v), 1e-9);
  EXPECT_NEAR(ParameterOf(plant, "kc_load"), 0.3 * fc_bar / 1.5, 1e-12);
  EXPECT_NEAR(ParameterOf(plant, "ks_load"), 0.3 * fs_bar / 1.5, 1e-12);
  // A given value replaces its default.
  EXPECT_EQ(ParameterOf(WithUnmodelled("quadratic-viscous:cq_pos=0.25").plant_friction, "cq_pos"),
            0.25);
}

// Each bad setting is refused naming the key and what is wrong with it.
TEST(UnmodelledEffects, BadSettingsAreNamed) {
  const auto message = [](const std::vector<std::string>& assignments) {
    SimulationConfig config;
    try {
      for (const std::string& assignment : assignments) ApplyConfigOverride(assignment, &config);
      ResolveFriction(&config);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  const std::string key = "friction.unmodelled_effects=";
  EXPECT_EQ(message({key + "ripple"}).rfind("friction.unmodelled_effects 'ripple': unknown effect", 0), 0u)
      << message({key + "ripple"});
  EXPECT_NE(message({key + "quadratc-viscous"}).find("did you mean quadratic-viscous?"),
            std::string::npos);
  EXPECT_NE(message({key + "lugre;lugre"}).find("lugre already"), std::string::npos);
  EXPECT_NE(message({key + ";lugre"}).find("unknown effect ''"), std::string::npos);
  EXPECT_EQ(message({key + "lugre", "friction.model=none"}),
            "friction.unmodelled_effects 'lugre' needs a plant with friction, while "
            "friction.model is 'none'");
  // A step commands no speed, so the quadratic drag has no default size.
  EXPECT_NE(message({key + "quadratic-viscous", "reference.kind=step"})
                .find("cq_pos scales to the motion's peak speed, which is zero; give cq_pos a value"),
            std::string::npos);
  EXPECT_EQ(message({key + "quadratic-viscous:cq_pos=0.1,cq_neg=0.2", "reference.kind=step"}),
            "accepted");
  // A bad setting of the motion that sizes the effects is named by its own key.
  EXPECT_EQ(message({key + "stribeck-exponent", "scenario.duration=0"}),
            "scenario.duration must be > 0, while 0 was given");
}

// The closed loop feels the ripple that its compensation leaves out: it chatters more.
TEST(UnmodelledEffects, TheClosedLoopFeelsWhatTheCompensationLeavesOut) {
  SimulationConfig plain;
  plain.scenario.duration = 1.0;
  plain.scenario.initial_angle = 0.03;
  SimulationConfig rippled = plain;
  ApplyConfigOverride("friction.unmodelled_effects=position-ripple:harmonics=1,ripple_period=0.02,"
                      "ripple_a1=1,ripple_b1=0",
                      &rippled);
  const Metrics a = Simulate(plain).metrics, b = Simulate(rippled).metrics;
  EXPECT_NE(a.itae, b.itae);
  EXPECT_GT(b.chattering, a.chattering);
}

}  // namespace
}  // namespace frictune
