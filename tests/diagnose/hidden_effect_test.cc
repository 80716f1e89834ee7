// The statistical claims of the diagnosis, on data with hidden effects (docs/diagnosis.md,
// "How well it works"): each effect is named in at least 9 of 10 draws across sizes and
// noise levels, and the model with it fits to within 15 % of the noise; with nothing
// hidden, nothing is named in at least 38 of 40 draws.

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "frictune/diagnose/diagnosis.h"
#include "hidden_effect_data.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::ReversalLog;
using testing::SinusoidLog;
using testing::Sweep;
using testing::Truth;

struct HiddenEffect {
  std::string effect;                                // its name, as diagnose reports it
  std::vector<std::map<std::string, double>> sizes;  // parameter values, cycled over the draws
  std::vector<double> noise;                         // torque noise sd [N*m], cycled
  std::function<SyntheticMotion()> motion;
};

// Draw d uses sizes[d % sizes] and noise[d % noise] with seed 100 + d.
void ExpectFound(const HiddenEffect& hidden, int draws, int needed) {
  int named = 0, close = 0;
  for (int d = 0; d < draws; ++d) {
    const auto& size = hidden.sizes[d % hidden.sizes.size()];
    const double noise = hidden.noise[d % hidden.noise.size()];
    const ParameterizedModel truth = Truth({ParseEffect(hidden.effect)}, size);
    const Measurements data = GenerateMeasurements(truth, hidden.motion(), noise, 100 + d);
    const Diagnosis diagnosis = Diagnose(data, FrictionModel(), DiagnoseOptions{});
    const bool found = diagnosis.missing_effect && *diagnosis.missing_effect == hidden.effect;
    named += found;
    const bool fits = found && std::abs(diagnosis.rms_after - noise) <= 0.15 * noise;
    close += fits;
    std::string verdicts;
    for (const CandidateResult& c : diagnosis.candidates) verdicts += "\n    " + c.name + ": " + c.verdict;
    if (!fits) {
      ADD_FAILURE() << hidden.effect << " draw " << d << " (noise " << noise << "): named "
                    << (diagnosis.missing_effect ? *diagnosis.missing_effect : "null") << ", RMS "
                    << diagnosis.current.rms << " -> " << diagnosis.rms_after << verdicts;
    }
  }
  std::printf("%s named in %d of %d draws, fit within 15 %% of the noise in %d\n", hidden.effect.c_str(), named,
              draws, close);
  EXPECT_GE(named, needed);
  EXPECT_GE(close, needed);
}

class HiddenEffects : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::kSanitized) GTEST_SKIP() << "statistical test of many fits; the optimised build runs it";
  }
};

TEST_F(HiddenEffects, QuadraticViscousIsNamed) {
  // c_q of 0.01-0.03 N*m*s^2/rad^2: 0.25-0.75 N*m at 5 rad/s, 3-8 % of the friction there.
  // The linear viscous term absorbs most of a small drag: at 0.05 N*m of noise on 120
  // rows c_q = 0.01 leaves the base model within 2 % of the noise and is not named
  // (docs/diagnosis.md, "Detection limits"), so the noise here is 0.01-0.03 N*m.
  ExpectFound({"quadratic-viscous",
               {{{"cq_pos", 0.01}, {"cq_neg", 0.01}}, {{"cq_pos", 0.02}, {"cq_neg", 0.015}},
                {{"cq_pos", 0.03}, {"cq_neg", 0.03}}},
               {0.01, 0.02, 0.03},
               [] { return Sweep(); }},
              10, 9);
}

TEST_F(HiddenEffects, StribeckExponentIsNamed) {
  // A sharper (delta 3-4) or slower (delta 1-1.3) fall from static to Coulomb friction.
  ExpectFound({"stribeck-exponent",
               {{{"delta_pos", 1.0}, {"delta_neg", 1.0}}, {{"delta_pos", 3.5}, {"delta_neg", 3.0}},
                {{"delta_pos", 1.3}, {"delta_neg", 4.0}}},
               {0.02, 0.05},
               [] { return Sweep(); }},
              10, 9);
}

TEST_F(HiddenEffects, LoadDependentIsNamed) {
  // 0.1-0.3 N*m of Coulomb friction per kg of payload, on a sweep at 0, 1 and 2 kg.
  ExpectFound({"load-dependent",
               {{{"kc_load", 0.1}, {"ks_load", 0.1}}, {{"kc_load", 0.2}, {"ks_load", 0.0}},
                {{"kc_load", 0.3}, {"ks_load", 0.2}}},
               {0.02, 0.05},
               [] { return Sweep({0.0, 1.0, 2.0}); }},
              10, 9);
}

TEST_F(HiddenEffects, TemperatureIsNamed) {
  // Coulomb friction falling by 0.01-0.03 N*m per degC and viscous by 0-0.01 per degC as
  // the oil warms from 25 to 45 degC along a sweep: 0.2-0.6 N*m over the run.
  ExpectFound({"temperature",
               {{{"kc_temp", -0.01}, {"kv_temp", -0.005}}, {{"kc_temp", -0.02}, {"kv_temp", 0.0}},
                {{"kc_temp", -0.03}, {"kv_temp", -0.01}}},
               {0.02, 0.05},
               [] {
                 SyntheticMotion m = Sweep({0.0}, {"temperature"});
                 m.temperature_start = 25.0;
                 m.temperature_end = 45.0;
                 return m;
               }},
              10, 9);
}

TEST_F(HiddenEffects, PositionRippleIsNamed) {
  // A ripple of 0.05-0.15 N*m (1-2 % of the friction), period 0.5 rad, on a log.
  ExpectFound({"position-ripple",
               {{{"ripple_period", 0.5}, {"ripple_a1", 0.05}, {"ripple_b1", 0.03}, {"ripple_a2", 0.0}, {"ripple_b2", 0.0}},
                {{"ripple_period", 0.5}, {"ripple_a1", 0.1}, {"ripple_b1", 0.0}, {"ripple_a2", 0.03}, {"ripple_b2", 0.0}},
                {{"ripple_period", 0.5}, {"ripple_a1", 0.0}, {"ripple_b1", 0.15}, {"ripple_a2", 0.0}, {"ripple_b2", 0.05}}},
               {0.02, 0.05},
               [] { return SinusoidLog(); }},
              10, 9);
}

TEST_F(HiddenEffects, InertiaIsNamed) {
  // A joint inertia of 0.02-0.05 kg*m^2 accelerated at up to 2.5 rad/s^2: 0.05-0.13 N*m,
  // acceleration differentiated from speed over time.
  ExpectFound({"inertia", {{{"inertia", 0.02}}, {{"inertia", 0.035}}, {{"inertia", 0.05}}}, {0.01, 0.02},
               [] { return SinusoidLog(); }},
              10, 9);
}

TEST_F(HiddenEffects, LugreIsNamed) {
  // Bristle stiffnesses of 500-8000 N*m/rad (the breakaway torque of about 6-13 N*m
  // deflects the contact by 0.8-25 mrad before it slides) with light damping, sigma0
  // times 0.5-0.6 ms, on a 1,000-row log of speed reversals. At 0.05 N*m of noise
  // sigma1's 95 % interval is about as wide as its value; a damping may be zero, so it is
  // judged by its interval alone (ParameterSpec::may_be_zero) and the name is not withheld
  // (docs/diagnosis.md, "Detection limits").
  ExpectFound({"lugre",
               {{{"sigma0", 500.0}, {"sigma1", 0.3}}, {{"sigma0", 2000.0}, {"sigma1", 1.0}},
                {{"sigma0", 8000.0}, {"sigma1", 4.0}}},
               {0.02, 0.05},
               [] { return ReversalLog(); }},
              10, 9);
}

}  // namespace
}  // namespace frictune
