// Every effect of the library identified on synthetic data whose truth is known: the
// statistical contract of the fit (coverage of the 95 % intervals, RMS at the noise), the
// "error falls" story, combinations, an effect of zero size and one the data cannot see.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/synthetic.h"
#include "frictune/identify/model_data.h"
#include "frictune/identify/pipeline.h"
#include "test_support.h"

namespace frictune {
namespace {

// A motion of about 300 rows that makes the effect's signal vary: small enough for a
// dozen fits per effect in seconds, large enough that the RMS of one fit lies within
// about 4 % (one standard deviation, 1/sqrt(2N)) of the noise.
SyntheticMotion MotionFor(const std::string& effect) {
  SyntheticMotion motion;
  motion.speeds = ParseSpeedSweep("log:0.02:5:50");
  motion.samples_per_speed = 3;
  if (effect == "temperature") {
    // Three passes of the sweep during one warm-up from 20 to 60 degC: every speed is
    // seen at three temperatures. A single pass would tie the temperature to the speed,
    // and the base curve would absorb the effect (measured: base RMS 1.09 times the noise).
    motion.samples_per_speed = 1;
    motion.repeats = 3;
    motion.temperature_start = 20.0;
    motion.temperature_end = 60.0;
  } else if (effect == "load-dependent") {
    motion.samples_per_speed = 1;
    motion.loads = {0.0, 5.0, 10.0};
  } else if (effect == "position-ripple") {
    // 15 samples 20 ms apart at each of 20 speeds: about 2 rad of travel, ten periods.
    motion.speeds = ParseSpeedSweep("log:0.05:2:10");
    motion.samples_per_speed = 15;
    motion.sample_time = 0.02;
  } else if (effect == "inertia") {
    // Up to 4 rad/s, so the negative branch's Stribeck speed (1.27 rad/s) lies well
    // inside the range; up to 2 rad/s its linearised intervals cover only 85 %.
    motion.kind = SyntheticMotion::Kind::kSinusoid;
    motion.peak_speed = 4.0;
    motion.frequency = 0.5;
    motion.duration = 3.0;
    motion.sample_time = 0.01;
    // The exact acceleration: differentiating the speed over time (the other way the
    // effect reads a log) smooths the peaks and biases J by about 0.5 %, more than its
    // standard error here.
    motion.columns = {"acceleration"};
  } else if (effect == "lugre") {
    // Three reversals at 8 rad/s^2, 5 ms apart.
    motion.kind = SyntheticMotion::Kind::kReversals;
    motion.peak_speed = 2.0;
    motion.frequency = 1.0;
    motion.duration = 1.5;
    motion.sample_time = 5e-3;
  }
  return motion;
}

// The paper's Table 2 with `effects` at WithDefaultEffects' sizes times `size` (the ripple
// period kept: the motion sets it).
ParameterizedModel Truth(const std::string& effects, const SyntheticMotion& motion,
                         double size = 1.0) {
  ParameterizedModel truth = WithDefaultEffects(PaperTable2Model(), ParseEffectList(effects), SizesOf(motion));
  const std::vector<std::string> names = truth.model.ParameterNames();
  for (std::size_t i = StribeckParameters::kSize; i < names.size(); ++i) {
    if (names[i] != "ripple_period") truth.params[i] *= size;
  }
  return truth;
}

Fit Identify(const std::string& method, const Measurements& data, const std::string& effects,
             const PipelineOptions& options = PipelineOptions()) {
  const FrictionModel model(effects.empty() ? std::vector<Effect>{} : ParseEffectList(effects));
  const DataScale scale = ScaleOf(data);
  const IdentificationPipeline pipeline(method, options);
  return pipeline.Identify(data, model, scale, DefaultBounds(model, scale));
}

// The effect's size and the noise [N*m] of coverage draw `draw`, whose data are seeded
// with 100 + draw.
double SizeOf(int draw) { return draw % 2 == 0 ? 1.0 : 1.5; }
double NoiseOf(int draw) { return (draw / 2) % 2 == 0 ? 0.02 : 0.05; }
constexpr int kDraws = 10;

// Coverage of the 95 % intervals over draws that vary the seed, the effect's size (x1 and
// x1.5) and the noise (0.02 and 0.05 N*m, about 0.3 % and 0.8 % of the torque). The
// contract, "every parameter within its interval in at least 90 % of draws", is checked in
// the form ten draws can decide without failing by chance:
//   - pooled over parameters and draws, at least 90 % covered: with 95 % intervals the
//     share has mean 0.95 and, over 10 draws of 10 to 14 parameters, a standard deviation
//     near 0.02, so 0.90 is 2.5 standard deviations below;
//   - per parameter, at most 3 misses in 10: a biased parameter is caught, while 4 or more
//     misses happen by chance with probability 0.1 %.
// The interval is value +- t * standard error, also for a parameter flagged only because
// its interval is wide (Fc_neg of Table 2, 0.31 N*m, is barely seen above 0.02 rad/s);
// a parameter without a standard error (on a bound, rank deficient) counts as a miss.
// RMS: within 10 % of the noise on average over the draws (the mean of ten has a standard
// deviation near 1.5 %), and within 20 % in each draw (five standard deviations).
// A global search on a budget may stop in a local minimum: `trapped_allowed` draws whose
// RMS stays above 1.2 times the noise are counted and left out of the coverage.
void CheckCoverage(const std::string& effect, const std::string& method,
                   const PipelineOptions& options = PipelineOptions(), int trapped_allowed = 0) {
  const SyntheticMotion motion = MotionFor(effect);
  int pairs = 0, covered = 0, trapped = 0;
  double rms_ratio_sum = 0.0;
  std::vector<int> misses;
  std::vector<std::string> names;
  for (int draw = 0; draw < kDraws; ++draw) {
    const double noise = NoiseOf(draw);
    const ParameterizedModel truth = Truth(effect, motion, SizeOf(draw));
    const Measurements data = GenerateMeasurements(truth, motion, noise, 100 + draw);
    PipelineOptions seeded = options;
    seeded.ga.seed = 7 + draw;
    const Fit fit = Identify(method, data, effect, seeded);
    SCOPED_TRACE(method + " on " + effect + ", draw " + std::to_string(draw));
    ASSERT_TRUE(fit.uncertainty.has_value());
    ASSERT_EQ(fit.params.size(), truth.params.size());
    if (fit.rms / noise > 1.2 && trapped < trapped_allowed) {
      ++trapped;
      std::cout << "  trapped: " << effect << " " << method << " draw " << draw << ", RMS "
                << fit.rms / noise << " times the noise\n";
      continue;
    }
    EXPECT_NEAR(fit.rms / noise, 1.0, 0.20);
    rms_ratio_sum += fit.rms / noise;
    names = fit.layout.Names();
    misses.resize(names.size(), 0);
    for (std::size_t i = 0; i < truth.params.size(); ++i) {
      const ParameterUncertainty& u = fit.uncertainty->parameters[i];
      const double half = fit.uncertainty->t_quantile * u.standard_error;
      const bool hit = std::isfinite(half) && std::abs(fit.params[i] - truth.params[i]) <= half;
      ++pairs;
      covered += hit;
      if (!hit) {
        ++misses[i];
        std::cout << "  miss: " << effect << " " << method << " draw " << draw << " " << names[i]
                  << " true " << truth.params[i] << " fit " << fit.params[i] << " +- " << half
                  << (u.reason.empty() ? "" : " (" + u.reason + ")") << "\n";
      }
    }
  }
  EXPECT_NEAR(rms_ratio_sum / (kDraws - trapped), 1.0, 0.10);
  EXPECT_GE(static_cast<double>(covered) / pairs, 0.90) << covered << " of " << pairs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_LE(misses[i], 3) << names[i] << " missed in " << misses[i] << " of " << kDraws;
  }
}

class EffectFitTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EffectFitTest, SeparableCoversTheTruthAndReachesTheNoise) {
  if (testing::kSanitized) GTEST_SKIP() << "statistical test of full optimiser runs";
  CheckCoverage(GetParam(), "separable");
}

// LuGre by ga+ceres, the method its lack of separable structure leaves. LuGre's stiffness
// couples every parameter, and the GA must find the basin before Ceres refines it. Measured
// on these draws with the island GA: 300 over 500 generations left two of ten draws in the
// Table 2 sweep's deceptive minimum of the positive branch (Fc_pos = 0, vs_pos near 2;
// RMS 1.3 to 1.4 times the noise), 300 over 1000 generations (300 000 evaluations, a
// tenth of the paper's budget) leaves one, which is what this test allows and spends: the
// other nine must cover the truth. The full budget (`--method ga+ceres` as shipped) is
// what to use on real data.
TEST(EffectFitTest, GaCeresCoversTheLugreTruthAndReachesTheNoise) {
  if (testing::kSanitized) GTEST_SKIP() << "statistical test of full optimiser runs";
  PipelineOptions options;
  options.ga.population = 300;
  options.ga.generations = 1000;
  options.ga.migration_interval = 100;
  options.ga.threads = 1;
  CheckCoverage("lugre", "ga+ceres", options, /*trapped_allowed=*/1);
}

// LuGre has no separable structure: the solver says so and the pipeline refuses it,
// naming the method to use instead.
TEST(EffectFitTest, SeparableRefusesLugreNamingTheAlternative) {
  const FrictionModel model(ParseEffectList("lugre"));
  EXPECT_NE(SeparableInapplicability(model).find("ga+ceres"), std::string::npos)
      << SeparableInapplicability(model);
  const SyntheticMotion motion = MotionFor("lugre");
  const Measurements data = GenerateMeasurements(Truth("lugre", motion), motion, 0.02, 1);
  EXPECT_THROW(Identify("separable", data, "lugre"), std::invalid_argument);
}

// The error falls: the base model alone leaves an RMS clearly above the noise on data
// with the effect (its default size: what a real drive shows), and adding the effect
// brings it to the noise.
TEST_P(EffectFitTest, AddingTheMissingEffectBringsTheErrorDownToTheNoise) {
  const std::string effect = GetParam();
  const SyntheticMotion motion = MotionFor(effect);
  const double noise = 0.02;
  const Measurements data = GenerateMeasurements(Truth(effect, motion), motion, noise, 5);
  const Fit base = Identify("separable", data, "");
  const Fit with = Identify("separable", data, effect);
  EXPECT_GT(base.rms, 1.5 * noise) << "base model on " << effect;
  EXPECT_NEAR(with.rms / noise, 1.0, 0.10) << "with " << effect;
}

// The name of a test instance: the effect's, with '_' for '-'.
std::string EffectTestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryEffect, EffectFitTest,
                         ::testing::Values("stribeck-exponent", "quadratic-viscous",
                                           "position-ripple", "temperature", "load-dependent",
                                           "inertia"),
                         EffectTestName);

// The inertia's default box (friction/effects/inertia.cc) on the coverage draws: at
// least 9 times narrower than the physical +-2 tau / a_max (+-1.77 kg*m^2 here; measured
// 9.9 times for J = 0.090, 14.7 for 0.060), and the truth in its inner half.
TEST(InertiaBox, IsNineTimesTighterThanThePhysicalBoxOnTheCoverageDraws) {
  const SyntheticMotion motion = MotionFor("inertia");
  const FrictionModel model(ParseEffectList("inertia"));
  for (int draw = 0; draw < kDraws; ++draw) {
    const ParameterizedModel truth = Truth("inertia", motion, SizeOf(draw));
    const DataScale scale = ScaleOf(GenerateMeasurements(truth, motion, NoiseOf(draw), 100 + draw));
    const ParameterBounds bounds = DefaultBounds(model, scale);
    const int i = model.Layout(scale).IndexOf("inertia");
    const double half = 0.5 * (bounds.upper[i] - bounds.lower[i]);
    const double centre = 0.5 * (bounds.upper[i] + bounds.lower[i]);
    EXPECT_LE(9.0 * half, 2.0 * scale.torque / scale.max_acceleration)
        << draw << ": [" << bounds.lower[i] << ", " << bounds.upper[i] << "]";
    EXPECT_LE(std::abs(truth.params[i] - centre), 0.5 * half) << draw;
  }
}

// The static effects by ga+ceres as shipped (the island GA, M = 300 over 10,000
// generations, then Ceres): a global search, so one draw of ten may end in a local
// minimum (the contract asks for 90 % of draws); the other nine must cover the truth.
// Measured on these draws: one trapped for quadratic-viscous (a negative drag balanced by
// a larger viscous term, RMS 1.31 times the noise), none for the others. Inertia needs
// its box centred on the log's least-squares estimate (friction/effects/inertia.cc): in
// the physical box, 10 to 15 times wider, two draws of ten end with all four islands in
// the deceptive minimum of the positive branch (Fc_pos = 0, vs_pos near 3.5 rad/s, RMS 3.7
// times the noise; docs/effects.md); in the estimated one none does, and the parameters
// missed are those separable misses on the same draws, at the same values. With the GA
// seeds moved by 1000 and 2000, the estimated box left 1 and 0 draws trapped, the
// physical one 0 and 2.
class GaCeresEffectFitTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GaCeresEffectFitTest, CoversTheTruthAndReachesTheNoise) {
  if (testing::kSanitized) GTEST_SKIP() << "statistical test of full optimiser runs";
  CheckCoverage(GetParam(), "ga+ceres", PipelineOptions(), /*trapped_allowed=*/1);
}

INSTANTIATE_TEST_SUITE_P(StaticEffects, GaCeresEffectFitTest,
                         ::testing::Values("stribeck-exponent", "quadratic-viscous",
                                           "position-ripple", "temperature", "load-dependent",
                                           "inertia"),
                         EffectTestName);

// Two and three effects together fit to the noise, and naming them in another order gives
// the same optimum: the model keeps its canonical order.
TEST(EffectCombinationTest, TwoAndThreeEffectsFitInAnyOrder) {
  SyntheticMotion motion = MotionFor("position-ripple");
  motion.temperature_start = 20.0;
  motion.temperature_end = 60.0;
  const double noise = 0.02;
  for (const auto& [effects, reversed] :
       {std::pair<std::string, std::string>{"quadratic-viscous,stribeck-exponent",
                                            "stribeck-exponent,quadratic-viscous"},
        {"position-ripple,quadratic-viscous,temperature",
         "temperature,position-ripple,quadratic-viscous"}}) {
    SCOPED_TRACE(effects);
    const Measurements data = GenerateMeasurements(Truth(effects, motion), motion, noise, 9);
    const Fit fit = Identify("separable", data, effects);
    const Fit other = Identify("separable", data, reversed);
    EXPECT_NEAR(fit.rms / noise, 1.0, 0.10);
    ASSERT_EQ(fit.layout.Names(), other.layout.Names());
    for (std::size_t i = 0; i < fit.params.size(); ++i) {
      EXPECT_NEAR(fit.params[i], other.params[i], 1e-9 * (1.0 + std::abs(fit.params[i])))
          << fit.layout[i].name;
    }
  }
}

// An effect whose true size is zero fits to about zero (inside its 95 % interval) and
// does not make the fit worse: the base model is the effect model at zero coefficients,
// so the exact solver's optimum with the effect is at most the base optimum.
TEST(EffectCombinationTest, AnEffectOfZeroSizeFitsToZero) {
  for (const std::string effect : {"quadratic-viscous", "position-ripple", "load-dependent"}) {
    SCOPED_TRACE(effect);
    const SyntheticMotion motion = MotionFor(effect);
    const Measurements data = GenerateMeasurements(Truth(effect, motion, 0.0), motion, 0.02, 3);
    const Fit base = Identify("separable", data, "");
    const Fit with = Identify("separable", data, effect);
    EXPECT_LE(with.cost, base.cost * (1.0 + 1e-9));
    ASSERT_TRUE(with.uncertainty.has_value());
    for (int i = StribeckParameters::kSize; i < with.layout.size(); ++i) {
      if (with.layout[i].name == "ripple_period") continue;  // any period fits a zero ripple
      const ParameterUncertainty& u = with.uncertainty->parameters[i];
      EXPECT_LE(u.lower, 0.0) << with.layout[i].name;
      EXPECT_GE(u.upper, 0.0) << with.layout[i].name;
    }
  }
}

// A temperature coefficient on data at one temperature is flagged, with the reason in
// words, never reported as known.
TEST(EffectCombinationTest, ACoefficientTheDataCannotDetermineIsFlagged) {
  SyntheticMotion motion = MotionFor("temperature");
  motion.temperature_start = motion.temperature_end = 30.0;
  motion.columns = {"temperature"};
  const Measurements data = GenerateMeasurements(PaperTable2Model(), motion, 0.02, 4);
  const Fit fit = Identify("separable", data, "temperature");
  ASSERT_TRUE(fit.uncertainty.has_value());
  for (const char* name : {"kc_temp", "kv_temp"}) {
    const ParameterUncertainty& u = fit.uncertainty->parameters[fit.layout.IndexOf(name)];
    EXPECT_FALSE(u.well_identified) << name;
    EXPECT_NE(u.reason.find("temperature"), std::string::npos) << name << ": " << u.reason;
  }
  // The base parameters stay determined.
  EXPECT_TRUE(fit.uncertainty->parameters[StribeckParameters::kFcPos].well_identified);
}

// WithDefaultEffects keeps the base parameters, places every value by name in the
// canonical order, and sizes the effect by its documented rule.
TEST(SyntheticEffectsTest, DefaultSizesFollowTheDocumentedRules) {
  SyntheticMotion motion;
  motion.speeds = {-2.0, -0.5, 0.5, 2.0};
  motion.loads = {0.0, 4.0};
  const ParameterizedModel base = PaperTable2Model();
  const ParameterizedModel truth =
      WithDefaultEffects(base, ParseEffectList("load-dependent,quadratic-viscous"), SizesOf(motion));
  EXPECT_EQ(truth.model.EffectNames(),
            (std::vector<std::string>{"load-dependent", "quadratic-viscous"}));
  for (int i = 0; i < StribeckParameters::kSize; ++i) EXPECT_EQ(truth.params[i], base.params[i]);
  const auto value = [&](const char* name) {
    return truth.params[truth.model.Layout(DataScale{}).IndexOf(name)];
  };
  const double* x = base.params.data();
  EXPECT_NEAR(value("kc_load"), 0.3 * 0.5 * (x[0] + x[4]) / 4.0, 1e-15);
  EXPECT_NEAR(value("ks_load"), 0.3 * 0.5 * (x[1] + x[5]) / 4.0, 1e-15);
  EXPECT_NEAR(value("cq_pos"), 0.1 * (x[0] + x[3] * 2.0) / 4.0, 1e-15);
  EXPECT_NEAR(value("cq_neg"), 0.1 * (x[4] + x[7] * 2.0) / 4.0, 1e-15);
  EXPECT_THROW(WithDefaultEffects(truth, ParseEffectList("quadratic-viscous"), SizesOf(motion)),
               std::invalid_argument);
}

// Repeated passes during a warm-up show each speed at as many temperatures, in order.
TEST(SyntheticEffectsTest, RepeatedPassesSeeEachSpeedAtSeveralTemperatures) {
  SyntheticMotion motion;
  motion.speeds = {-1.0, 0.5, 2.0};
  motion.repeats = 3;
  motion.loads = {0.0, 4.0};
  motion.temperature_start = 20.0;
  motion.temperature_end = 42.0;
  motion.columns = {"temperature", "load"};
  const Measurements data = GenerateMeasurements(PaperTable2Model(), motion, 0.0, 1);
  ASSERT_EQ(data.size(), 18u);  // 3 speeds x 3 passes x 2 payloads
  const std::vector<double>& t = data.signals.at("temperature");
  const std::vector<double>& m = data.signals.at("load");
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_EQ(data.speed[i], motion.speeds[i % 3]);
    EXPECT_NEAR(t[i], 20.0 + 22.0 * i / 17.0, 1e-12);
    EXPECT_EQ(m[i], i < 9 ? 0.0 : 4.0);
  }
  motion.repeats = 0;
  EXPECT_THROW(GenerateMeasurements(PaperTable2Model(), motion, 0.0, 1), std::invalid_argument);
}

// The passes of a time-ordered log follow one another without a jump in speed: a pass of
// segments ramps back to rest after its last speed, and a sinusoid of 3.3 periods runs on
// into the next pass instead of starting again from zero.
TEST(SyntheticEffectsTest, PassesFollowOneAnotherWithoutAJumpInSpeed) {
  SyntheticMotion segments;
  segments.kind = SyntheticMotion::Kind::kSegments;
  segments.speeds = {0.5, -2.0, 3.0};
  segments.samples_per_speed = 20;
  segments.ramp_time = 0.01;  // 10 samples, so a ramp moves by a 11th of its change a step
  segments.loads = {0.0, 1.0};
  segments.repeats = 2;
  segments.columns = {"time", "acceleration"};
  SyntheticMotion sinusoid;
  sinusoid.kind = SyntheticMotion::Kind::kSinusoid;
  sinusoid.duration = 3.3;
  sinusoid.frequency = 1.0;
  sinusoid.peak_speed = 2.0;
  sinusoid.loads = {0.0, 1.0};
  sinusoid.columns = {"time", "acceleration"};
  const double dt = 1e-3;
  // The largest change of speed from one sample to the next: 5 / 11 on the ramp from -2 to
  // 3 rad/s, and peak_speed w dt on the sinusoid.
  for (const auto& [motion, largest_step] :
       {std::pair{segments, 5.0 / 11.0}, std::pair{sinusoid, 2.0 * 2.0 * M_PI * dt}}) {
    const Measurements data = GenerateMeasurements(PaperTable2Model(), motion, 0.0, 1);
    const std::vector<double>& time = data.signals.at("time");
    const std::vector<double>& acceleration = data.signals.at("acceleration");
    ASSERT_GE(data.size(), 400u);  // 4 passes of 100 rows, or 6,600 of the sinusoid
    for (std::size_t i = 1; i < data.size(); ++i) {
      ASSERT_NEAR(time[i] - time[i - 1], dt, 1e-9) << i;  // no sample left out
      ASSERT_LE(std::abs(data.speed[i] - data.speed[i - 1]), largest_step + 1e-12) << i;
      // The recorded acceleration is the speed's own: at most one step's worth off.
      ASSERT_LE(std::abs(data.speed[i] - data.speed[i - 1] - acceleration[i] * dt),
                largest_step + 1e-12) << i;
    }
  }
}

TEST(SyntheticEffectsTest, HiddenEffectValuesReplaceTheDefaults) {
  const HiddenEffect ripple = ParseHiddenEffect("position-ripple:harmonics=3,ripple_a3=0.2");
  EXPECT_EQ(ripple.effect.harmonics, 3);
  ASSERT_EQ(ripple.values.size(), 1u);
  SyntheticMotion motion;
  motion.speeds = {-1.0, 1.0};
  motion.samples_per_speed = 100;
  const ParameterizedModel truth = WithHiddenEffects(PaperTable2Model(), {ripple}, SizesOf(motion));
  EXPECT_EQ(truth.params[truth.model.Layout(DataScale{}).IndexOf("ripple_a3")], 0.2);
  // A parameter of another harmonic count, an unknown key, a bad number: each named.
  for (const char* bad : {"position-ripple:ripple_a3=0.2", "quadratic-viscous:cq=1",
                          "quadratic-viscous:cq_pos=x", "inertia:inertia=1,inertia=2"}) {
    try {
      ParseHiddenEffect(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_NE(std::string(error.what()).find(bad), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace frictune
