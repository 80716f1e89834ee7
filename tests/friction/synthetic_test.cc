#include "frictune/friction/synthetic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "frictune/data/speed_sweep.h"
#include "test_support.h"

namespace frictune {
namespace {

TEST(GenerateMeasurements, NoiseFreeIsTheModelAndNoiseHasTheRequestedSpread) {
  const StribeckParameters p = StribeckParameters::PaperTable2();
  const std::vector<double> speeds = ParseSpeedSweep("log:0.02:5:2000");
  const Measurements exact = testing::StribeckSweep(p, "log:0.02:5:2000", 0.0, 1);
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    EXPECT_EQ(exact.speed[i], speeds[i]);
    EXPECT_EQ(exact.torque[i], testing::BaseTorque(p.data(), speeds[i]));
  }
  const Measurements noisy = testing::StribeckSweep(p, "log:0.02:5:2000", 0.05, 9);
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const double e = noisy.torque[i] - exact.torque[i];
    sum += e;
    sum_sq += e * e;
  }
  const double n = static_cast<double>(speeds.size());
  // 4000 draws: the sample sd is within about 3 standard errors (0.05/sqrt(2n)) of 0.05.
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.05, 3 * 0.05 / std::sqrt(2 * n));
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.05 / std::sqrt(n));
  EXPECT_EQ(testing::StribeckSweep(p, "log:0.02:5:2000", 0.05, 9).torque, noisy.torque);
  EXPECT_THROW(testing::StribeckSweep(p, "log:0.02:5:2000", -1.0, 9), std::invalid_argument);
}

TEST(GenerateMeasurements, ASweepHeldAtEachSpeedIntegratesPositionAndRampsTemperature) {
  ParameterizedModel truth = PaperTable2Model();
  SyntheticMotion motion;
  motion.speeds = {-1.0, 2.0};
  motion.samples_per_speed = 3;
  motion.sample_time = 0.1;
  motion.temperature_start = 20.0;
  motion.temperature_end = 30.0;
  motion.loads = {0.5, 1.5};
  motion.columns = {"time", "position", "temperature", "load"};
  const Measurements data = GenerateMeasurements(truth, motion, 0.0, 1);
  ASSERT_EQ(data.size(), 12u);
  const auto& x = data.signals.at("position");
  // Position integrates the speed held over each sample: -0.1 per sample, then +0.2.
  EXPECT_NEAR(x[1] - x[0], -0.1, 1e-12);
  EXPECT_NEAR(x[4] - x[3], 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(data.signals.at("temperature").front(), 20.0);
  EXPECT_DOUBLE_EQ(data.signals.at("temperature").back(), 30.0);
  EXPECT_EQ(data.signals.at("load")[5], 0.5);
  EXPECT_EQ(data.signals.at("load")[6], 1.5);
  EXPECT_NEAR(data.signals.at("time")[11], 1.1, 1e-12);
}

TEST(GenerateMeasurements, WritesTheColumnsTheEffectsNeed) {
  ParameterizedModel truth;
  truth.model = FrictionModel(ParseEffectList("position-ripple:harmonics=1,inertia"));
  truth.params = {7, 6, 0.4, 1, 0.3, 6, 1.3, 1.8, 0.4, 0.2, 0.0, 0.01};
  SyntheticMotion motion;
  motion.kind = SyntheticMotion::Kind::kSinusoid;
  motion.duration = 1.0;
  const Measurements data = GenerateMeasurements(truth, motion, 0.0, 1);
  EXPECT_TRUE(data.signals.count("position"));
  EXPECT_TRUE(data.signals.count("time"));
  EXPECT_FALSE(data.signals.count("temperature"));
  EXPECT_EQ(data.size(), 1000u);
}

}  // namespace
}  // namespace frictune
