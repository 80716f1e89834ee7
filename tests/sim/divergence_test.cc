// No NaN or Inf leaves the simulator: over random valid configurations, gentle and
// aggressive, every run either gives finite samples and metrics or stops with
// SimulationDiverged ("diverged at t = ... s").

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "frictune/sim/config.h"
#include "frictune/sim/simulation.h"
#include "frictune/sim/simulator.h"
#include "test_support.h"

namespace frictune {
namespace {

// The gains of every controller, scaled together by one random factor per run.
const std::vector<std::string>& GainKeys() {
  static const std::vector<std::string> keys = {
      "anftsm.k1", "anftsm.k2", "anftsm.k", "anftsm.eta", "anftsm.gamma",
      "smc.lambda", "smc.k", "smc.switching_gain", "smc.eta",
      "tsm.alpha", "tsm.switching_gain", "tsm.eta",
      "ntsm.beta", "ntsm.switching_gain", "ntsm.eta",
      "pid.kp", "pid.ki", "pid.kd"};
  return keys;
}

double* Field(SimulationConfig& config, const std::string& key) {
  for (const ConfigField& field : ConfigFields(config)) {
    if (field.key == key) return std::get<double*>(field.target);
  }
  ADD_FAILURE() << "no key " << key;
  return nullptr;
}

SimulationConfig RandomConfig(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double low, double high) {
    return low * std::pow(high / low, unit(rng));
  };
  auto pick = [&](const std::vector<std::string>& choices) {
    return choices[static_cast<std::size_t>(unit(rng) * choices.size()) % choices.size()];
  };
  SimulationConfig config;
  config.controller = pick(ControllerKinds());
  config.plant.payload = 3.0 * unit(rng);
  config.nominal_payload = 3.0 * unit(rng);
  config.control.sample_time = log_uniform(2e-4, 1e-2);
  config.control.substeps = 1 + static_cast<int>(8 * unit(rng));
  // Up to a drive far stronger than the real one: only then can gains blow the loop up.
  config.control.current_limit = log_uniform(0.5, 1e12);
  const double gain_scale = log_uniform(1e-2, 1e8);
  for (const std::string& key : GainKeys()) *Field(config, key) *= gain_scale;
  config.disturbance.kind = pick({"none", "step", "sinusoid", "noise", "sum"});
  config.sensor.kind = pick({"exact", "encoder"});
  config.reference.kind = pick({"sinusoid", "step", "point-to-point"});
  config.friction_compensation = pick({"model", "off"});
  config.scenario.initial_angle = 0.5 * (unit(rng) - 0.5);
  config.scenario.initial_speed = 2.0 * (unit(rng) - 0.5);
  config.scenario.duration = 0.5;
  config.scenario.seed = rng();
  return config;
}

TEST(Divergence, EveryRunIsFiniteOrStopsSayingWhenItDiverged) {
  std::mt19937_64 rng(20261215);
  int finite = 0, diverged = 0, refused = 0;
  // The sanitizers slow numerical code a hundredfold: fewer runs there check memory
  // safety, the optimised build checks the property over the full draw.
  const int runs = testing::kSanitized ? 30 : 300;
  for (int run = 0; run < runs; ++run) {
    const SimulationConfig config = RandomConfig(rng);
    const std::string label = "run " + std::to_string(run) + ": " + config.controller +
                              ", current limit " + std::to_string(config.control.current_limit);
    try {
      const SimulationResult result = Simulate(config);
      const Metrics& m = result.metrics;
      for (double value : {m.iae, m.ise, m.itae, m.steady_rms_error.value_or(0.0),
                           m.max_abs_current, m.chattering, m.final_uncertainty_estimate}) {
        ASSERT_TRUE(std::isfinite(value)) << label;
      }
      if (m.convergence_time) {
        ASSERT_TRUE(std::isfinite(*m.convergence_time)) << label;
      }
      for (const TrajectorySample& p : result.trajectory) {
        ASSERT_TRUE(std::isfinite(p.angle) && std::isfinite(p.current) &&
                    std::isfinite(p.sliding_variable) && std::isfinite(p.friction_torque))
            << label << " at t = " << p.time;
      }
      // nlohmann writes a NaN as null: a metric must never come back as one.
      const nlohmann::json json = SimulationResultToJson(config, result);
      for (const char* key : {"iae", "ise", "itae", "max_abs_current", "chattering"}) {
        ASSERT_TRUE(json.at("metrics").at(key).is_number()) << label << " " << key;
      }
      ++finite;
    } catch (const SimulationDiverged& error) {
      const std::string message = error.what();
      ASSERT_EQ(message.rfind("diverged at t = ", 0), 0u) << label << ": " << message;
      ASSERT_GE(error.time(), 0.0) << label;
      ASSERT_LE(error.time(), config.scenario.duration + config.control.sample_time) << label;
      ++diverged;
    } catch (const std::invalid_argument&) {
      ++refused;  // e.g. a substep too long for the stiction slope: refused before running
    }
  }
  // The full draw covers both outcomes, so the property is tested where it matters.
  if (!testing::kSanitized) {
    EXPECT_GT(finite, 50) << diverged << " diverged, " << refused << " refused";
    EXPECT_GT(diverged, 5) << finite << " finite, " << refused << " refused";
    EXPECT_LT(refused, 150) << finite << " finite, " << diverged << " diverged";
  }
  std::cout << "[ counts   ] " << finite << " finite, " << diverged << " diverged, " << refused
            << " refused\n";
}

// A gain so large that the first motor torque overflows to infinity stops the run at
// t = 0 instead of integrating an infinite state.
TEST(Divergence, AnInfiniteTorqueStopsAtTheFirstSample) {
  SimulationConfig config;
  config.controller = "pid";
  config.control.current_limit = std::numeric_limits<double>::max();
  config.pid.kp = 1e308;
  config.scenario.initial_angle = 1.0;
  try {
    Simulate(config);
    FAIL() << "no divergence";
  } catch (const SimulationDiverged& error) {
    EXPECT_EQ(error.time(), 0.0);
    EXPECT_NE(std::string(error.what()).find("not finite"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace frictune
