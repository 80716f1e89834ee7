// The inertia's default box: the least-squares estimate it is centred on, checked against
// exact data, and the box checked to contain the truth, with room, on generated logs.

#include "frictune/identify/inertia_estimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/synthetic.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/model_data.h"

namespace frictune {
namespace {

// Torque that the estimate's own model explains exactly: Coulomb and viscous per branch
// plus J a, on random speeds and accelerations.
struct ExactLog {
  std::vector<double> speed, acceleration, torque;
};
ExactLog Exact(double inertia, double noise_sd, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(-3.0, 3.0), acceleration(-5.0, 5.0);
  std::normal_distribution<double> noise(0.0, noise_sd);
  ExactLog log;
  for (int i = 0; i < 200; ++i) {
    const double v = speed(rng), a = acceleration(rng);
    const double friction = v > 0.0 ? 1.2 + 0.3 * v : -0.9 + 0.5 * v;
    log.speed.push_back(v);
    log.acceleration.push_back(a);
    log.torque.push_back(friction + inertia * a + noise(rng));
  }
  return log;
}

TEST(InertiaEstimate, RecoversTheInertiaOfTorqueItsModelExplains) {
  for (double inertia : {0.0, 0.04, -0.3}) {
    const ExactLog log = Exact(inertia, 0.0, 1);
    const InertiaEstimate estimate = EstimateInertia(log.speed, log.acceleration, log.torque);
    EXPECT_NEAR(estimate.value, inertia, 1e-12);
    EXPECT_LT(estimate.standard_error, 1e-12);
  }
}

// With noise of a known sd, the standard error is the textbook one: sd / |a free of the
// friction columns|, here near sd / (sqrt(200) * 5 / sqrt(3)) for a uniform in +-5; and
// the estimate lies within a few of them.
TEST(InertiaEstimate, StandardErrorMatchesTheNoise) {
  const double sd = 0.05;
  const double expected = sd / (std::sqrt(200.0) * 5.0 / std::sqrt(3.0));
  for (std::uint64_t seed : {2, 3, 4}) {
    const ExactLog log = Exact(0.1, sd, seed);
    const InertiaEstimate estimate = EstimateInertia(log.speed, log.acceleration, log.torque);
    EXPECT_NEAR(estimate.standard_error, expected, 0.15 * expected) << seed;
    EXPECT_NEAR(estimate.value, 0.1, 4.0 * expected) << seed;
  }
}

// No variation of a apart from the friction columns: zero, constant, or one value per
// branch. The estimate says so with an infinite error rather than dividing by ~0.
TEST(InertiaEstimate, AnAccelerationTheFrictionExplainsGivesNoEstimate) {
  ExactLog log = Exact(0.1, 0.01, 5);
  for (int pattern = 0; pattern < 3; ++pattern) {
    for (std::size_t i = 0; i < log.speed.size(); ++i) {
      log.acceleration[i] = pattern == 0 ? 0.0 : pattern == 1 ? 2.0 : (log.speed[i] > 0 ? 1.0 : -3.0);
    }
    const InertiaEstimate estimate = EstimateInertia(log.speed, log.acceleration, log.torque);
    EXPECT_TRUE(std::isinf(estimate.standard_error)) << pattern;
    EXPECT_EQ(estimate.value, 0.0) << pattern;
  }
  EXPECT_THROW(EstimateInertia(log.speed, {1.0}, log.torque), std::invalid_argument);
}

// The inertia's box in the bounds every command derives (identify/bounds.h).
struct Box {
  double lower, upper, physical;  // physical: the half-width 2 tau / a_max
};
Box InertiaBox(const Measurements& data) {
  const FrictionModel model(ParseEffectList("inertia"));
  const DataScale scale = ScaleOf(data);
  const ParameterBounds bounds = DefaultBounds(model, scale);
  model.Layout(scale).Validate(bounds);
  const int i = model.Layout(scale).IndexOf("inertia");
  return {bounds.lower[i], bounds.upper[i],
          2.0 * scale.torque / std::max(scale.max_acceleration, 1e-6)};
}

// `kind` "segments+" runs the segments on the positive branch alone.
SyntheticMotion Motion(std::string kind, const std::string& column) {
  SyntheticMotion motion;
  const bool one_branch = kind == "segments+";
  if (one_branch) kind = "segments";
  motion.kind = ParseMotionKind(kind);
  motion.speeds = one_branch ? std::vector<double>{0.05, 0.2, 0.5, 1.0, 2.0, 4.0}
                             : ParseSpeedSweep("log:0.02:5:10");
  motion.samples_per_speed = 20;
  motion.sample_time = 0.01;
  motion.ramp_time = 0.2;
  motion.peak_speed = 2.0;
  motion.frequency = 0.5;
  motion.duration = 4.0;
  motion.columns = {column};
  return motion;
}

// The truth lies in the inner half of the box (at most half the half-width from its
// centre; measured: at most 0.17 of it) on a sinusoid, constant-speed segments joined by
// ramps (on both branches, and on the positive one alone) and slow reversals, each with
// the acceleration recorded or differentiated from time, with and without other effects
// that the estimate leaves out, for inertias of both signs, of zero, and from a tenth of
// the default size to five times it.
TEST(InertiaBox, ContainsTheTruthWithRoom) {
  for (const char* kind : {"sinusoid", "segments", "segments+", "reversals"}) {
    for (const char* column : {"acceleration", "time"}) {
      for (const std::string others : {"", "position-ripple", "lugre", "quadratic-viscous"}) {
        const SyntheticMotion motion = Motion(kind, column);
        const std::string effects = others.empty() ? "inertia" : others + ",inertia";
        const ParameterizedModel sized =
            WithDefaultEffects(PaperTable2Model(), ParseEffectList(effects), SizesOf(motion));
        const int j = sized.model.Layout(DataScale{}).IndexOf("inertia");
        for (double factor : {0.0, 0.1, 1.0, 5.0, -1.0, -5.0}) {
          ParameterizedModel truth = sized;
          truth.params[j] *= factor;
          const Measurements data = GenerateMeasurements(truth, motion, 0.02, 11);
          const Box box = InertiaBox(data);
          const double centre = 0.5 * (box.lower + box.upper), half = 0.5 * (box.upper - box.lower);
          EXPECT_LE(std::abs(truth.params[j] - centre), 0.5 * half)
              << kind << " " << column << " " << effects << " J = " << truth.params[j]
              << ": box [" << box.lower << ", " << box.upper << "]";
        }
      }
    }
  }
}

// `--bound inertia=LO:HI` replaces the estimated box, also one that excludes it.
TEST(InertiaBox, AUserBoundReplacesIt) {
  const SyntheticMotion motion = Motion("sinusoid", "acceleration");
  const Measurements data = GenerateMeasurements(
      WithDefaultEffects(PaperTable2Model(), ParseEffectList("inertia"), SizesOf(motion)), motion, 0.02, 13);
  const FrictionModel model(ParseEffectList("inertia"));
  const DataScale scale = ScaleOf(data);
  const int i = model.Layout(scale).IndexOf("inertia");
  ASSERT_GT(DefaultBounds(model, scale).lower[i], -1.0);
  const ParameterBounds bounds = DefaultBounds(model, scale, {"inertia=-3:-1"});
  EXPECT_EQ(bounds.lower[i], -3.0);
  EXPECT_EQ(bounds.upper[i], -1.0);
}

// A log without acceleration or time, and one whose acceleration column is all zero,
// give no estimate: the box is the physical one, valid for the layout.
TEST(InertiaBox, WithoutAnEstimateIsThePhysicalBox) {
  SyntheticMotion motion = Motion("sweep", "acceleration");
  motion.columns.clear();
  Measurements data = GenerateMeasurements(PaperTable2Model(), motion, 0.02, 12);
  ASSERT_EQ(data.signals.count("acceleration") + data.signals.count("time"), 0u);
  const DataScale scale = ScaleOf(data);
  EXPECT_TRUE(std::isinf(scale.inertia_standard_error));
  const ParameterLayout layout = FrictionModel(ParseEffectList("inertia")).Layout(scale);
  const ParameterSpec& spec = layout[layout.IndexOf("inertia")];
  EXPECT_DOUBLE_EQ(spec.upper, 2.0 * scale.torque / 1e-6);
  EXPECT_DOUBLE_EQ(spec.lower, -spec.upper);
  layout.Validate(layout.DefaultBounds());

  data.signals["acceleration"] = std::vector<double>(data.size(), 0.0);
  const Box box = InertiaBox(data);
  EXPECT_DOUBLE_EQ(box.upper, box.physical);
  EXPECT_DOUBLE_EQ(box.lower, -box.physical);
}

}  // namespace
}  // namespace frictune
