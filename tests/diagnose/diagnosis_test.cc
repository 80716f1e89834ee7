#include "frictune/diagnose/diagnosis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "frictune/diagnose/diagnosis_json.h"
#include "hidden_effect_data.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::AddTorque;
using testing::SinusoidLog;
using testing::Sweep;
using testing::Truth;

// The log on which every effect could be tried: time, position, temperature and load
// columns, a temperature rising 25 -> 40 degC and two payloads, 1,000 rows.
SyntheticMotion FullLog() {
  SyntheticMotion m = SinusoidLog(5.0);
  m.columns = {"time", "position", "temperature", "load"};
  m.temperature_start = 25.0;
  m.temperature_end = 40.0;
  m.loads = {0.0, 1.5};
  return m;
}

// Tests that run many fits of logs: skipped in the sanitizer build, where they take minutes.
class LongDiagnosis : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::kSanitized) GTEST_SKIP() << "many fits of long logs; the optimised build runs them";
  }
};

int NamedInDraws(const SyntheticMotion& motion, int draws) {
  int named = 0;
  for (int d = 0; d < draws; ++d) {
    const double noise = d % 2 ? 0.05 : 0.02;
    const Measurements data = GenerateMeasurements(PaperTable2Model(), motion, noise, 500 + d);
    const Diagnosis diagnosis = Diagnose(data, FrictionModel(), DiagnoseOptions{});
    if (diagnosis.missing_effect) {
      ++named;
      std::printf("draw %d names %s\n", d, diagnosis.missing_effect->c_str());
    }
  }
  return named;
}

TEST_F(LongDiagnosis, NothingHiddenInASweepNamesNothing) { EXPECT_LE(NamedInDraws(Sweep(), 40), 2); }

TEST_F(LongDiagnosis, NothingHiddenInALogWithEveryColumnNamesNothing) {
  EXPECT_LE(NamedInDraws(FullLog(), 40), 2);
}

TEST_F(LongDiagnosis, TwoHiddenEffectsAreFoundOneAfterTheOther) {
  const ParameterizedModel truth =
      Truth({ParseEffect("quadratic-viscous"), ParseEffect("load-dependent")},
            {{"cq_pos", 0.02}, {"cq_neg", 0.02}, {"kc_load", 0.2}, {"ks_load", 0.1}});
  const Measurements data = GenerateMeasurements(truth, Sweep({0.0, 1.0, 2.0}), 0.02, 7);
  const Diagnosis first = Diagnose(data, FrictionModel(), DiagnoseOptions{});
  ASSERT_TRUE(first.missing_effect);
  EXPECT_TRUE(first.remaining_structure);
  const std::string other = *first.missing_effect == "load-dependent" ? "quadratic-viscous" : "load-dependent";
  ASSERT_TRUE(*first.missing_effect == "quadratic-viscous" || *first.missing_effect == "load-dependent")
      << *first.missing_effect;
  const Diagnosis second = Diagnose(data, first.model_after, DiagnoseOptions{});
  ASSERT_TRUE(second.missing_effect);
  EXPECT_EQ(*second.missing_effect, other);
  EXPECT_NEAR(second.rms_after, 0.02, 0.003);
  EXPECT_FALSE(second.remaining_structure);

  const std::vector<Diagnosis> steps = DiagnoseUntilComplete(data, FrictionModel(), DiagnoseOptions{});
  ASSERT_EQ(steps.size(), 3u);  // two found, then nothing missing
  EXPECT_EQ(*steps[0].missing_effect, *first.missing_effect);
  EXPECT_EQ(*steps[1].missing_effect, other);
  EXPECT_FALSE(steps[2].missing_effect);
  EXPECT_TRUE(steps[2].model_after.Has(EffectKind::kQuadraticViscous));
  EXPECT_TRUE(steps[2].model_after.Has(EffectKind::kLoadDependent));
}

// The ripple of the log below: period 0.4 rad (eight over the 3.2 rad the sinusoid
// sweeps), 0.2 and 0.05 N*m harmonics.
const std::map<std::string, double> kRipple = {
    {"ripple_period", 0.4}, {"ripple_a1", 0.2}, {"ripple_b1", 0.1}, {"ripple_a2", 0.05}, {"ripple_b2", 0.05}};

const CandidateResult& CandidateNamed(const Diagnosis& d, const std::string& name) {
  for (const CandidateResult& c : d.candidates) {
    if (c.name == name) return c;
  }
  throw std::invalid_argument("no candidate " + name);
}

// DiagnosisToJson holds every number and word of a diagnosis (its fits, scores, verdicts,
// notes and the skipped effects), so equal JSON is an equal diagnosis.
std::string DiagnosedOnThreads(const Measurements& data, int threads) {
  DiagnoseOptions options;
  options.threads = threads;
  return DiagnosisToJson(Diagnose(data, FrictionModel(), options)).dump();
}

// Cogging and churning drag on a time-ordered log, where position, speed and time move
// together: fitted alone, the ripple leaves the drag's bias in the position bins, so its
// structure is gone only with the drag beside it (rule 4 beside a partner). The drag is
// found in the next step, from the ripple's fit, and the two bring the RMS to the noise
// (0.02 N*m; 15 % as for one effect). Seed 9 is one where the separable solver alone
// fits the model with both effects in another basin (RMS 0.031 N*m): the last step starts
// from the fit the step before found.
TEST_F(LongDiagnosis, CoggingAndDragOnALogAreFoundOneAfterTheOther) {
  std::map<std::string, double> values = kRipple;
  values.insert({{"cq_pos", 0.1}, {"cq_neg", 0.05}});
  const ParameterizedModel truth = Truth({ParseEffect("position-ripple"), ParseEffect("quadratic-viscous")}, values);
  const Measurements data = GenerateMeasurements(truth, SinusoidLog(), 0.02, 9);
  const std::vector<Diagnosis> steps = DiagnoseUntilComplete(data, FrictionModel(), DiagnoseOptions{});
  ASSERT_EQ(steps.size(), 3u);
  ASSERT_TRUE(steps[0].missing_effect);
  EXPECT_EQ(*steps[0].missing_effect, "position-ripple");
  const CandidateResult& ripple = CandidateNamed(steps[0], "position-ripple");
  EXPECT_FALSE(*ripple.targets_cleared);
  EXPECT_EQ(ripple.cleared_with, "quadratic-viscous");
  ASSERT_EQ(steps[0].notes.size(), 1u);
  EXPECT_NE(steps[0].notes[0].find("quadratic-viscous may be missing too"), std::string::npos) << steps[0].notes[0];
  ASSERT_TRUE(steps[1].missing_effect);
  EXPECT_EQ(*steps[1].missing_effect, "quadratic-viscous");
  EXPECT_FALSE(steps[2].missing_effect);
  EXPECT_NEAR(steps[2].current.rms, 0.02, 0.003);
  EXPECT_FALSE(steps[2].remaining_structure);
  // The candidates are fitted on threads of their own, their partners after them: the
  // same diagnosis on one thread as on two.
  EXPECT_EQ(DiagnosedOnThreads(data, 1), DiagnosedOnThreads(data, 2));
}

// Inertia and cogging on a sinusoid, whose acceleration is proportional to position: the
// base model's residual is mostly a straight line in position, which the periodogram
// removes before it looks for the ripple's period (0.4 rad, found within 2 %). Inertia,
// whose acceleration bins hold the ripple, is named beside it, then the ripple.
TEST_F(LongDiagnosis, InertiaAndCoggingOnASinusoidAreFoundOneAfterTheOther) {
  std::map<std::string, double> values = kRipple;
  values.insert({"inertia", 0.3});
  const ParameterizedModel truth = Truth({ParseEffect("position-ripple"), ParseEffect("inertia")}, values);
  const Measurements data = GenerateMeasurements(truth, SinusoidLog(), 0.02, 8);
  const std::vector<Diagnosis> steps = DiagnoseUntilComplete(data, FrictionModel(), DiagnoseOptions{});
  const SignalStructure* period = steps[0].structure.Find("position_period");
  ASSERT_NE(period, nullptr);
  EXPECT_NEAR(period->period, 0.4, 0.008);
  ASSERT_EQ(steps.size(), 3u);
  ASSERT_TRUE(steps[0].missing_effect);
  EXPECT_EQ(*steps[0].missing_effect, "inertia");
  EXPECT_EQ(CandidateNamed(steps[0], "inertia").cleared_with, "position-ripple");
  ASSERT_TRUE(steps[1].missing_effect);
  EXPECT_EQ(*steps[1].missing_effect, "position-ripple");
  EXPECT_NEAR(steps[2].current.rms, 0.02, 0.003);
  EXPECT_FALSE(steps[2].remaining_structure);
}

TEST_F(LongDiagnosis, ADriftInTimeIsStructureNoEffectExplains) {
  // 0.2 N*m of drift over the 10 s log (a warming joint without a temperature sensor),
  // noise 0.02 N*m.
  Measurements data = GenerateMeasurements(PaperTable2Model(), SinusoidLog(), 0.02, 3);
  AddTorque(&data, [](const Measurements& m, std::size_t i) { return 0.2 * m.signals.at("time")[i] / 10.0; });
  const Diagnosis d = Diagnose(data, FrictionModel(), DiagnoseOptions{});
  EXPECT_FALSE(d.missing_effect) << *d.missing_effect;
  EXPECT_TRUE(d.remaining_structure);
  ASSERT_FALSE(d.unexplained.empty());
  const SignalStructure* time = d.structure.Find("time");
  ASSERT_NE(time, nullptr);
  EXPECT_TRUE(time->significant);
}

TEST_F(LongDiagnosis, TemperatureRisingWithTimeIsIndistinguishableFromADrift) {
  SyntheticMotion motion = SinusoidLog();
  motion.columns = {"time", "position", "temperature"};
  motion.temperature_start = 25.0;
  motion.temperature_end = 45.0;
  const ParameterizedModel truth = Truth({ParseEffect("temperature")}, {{"kc_temp", -0.02}, {"kv_temp", 0.0}});
  const Measurements data = GenerateMeasurements(truth, motion, 0.02, 4);
  const Diagnosis d = Diagnose(data, FrictionModel(), DiagnoseOptions{});
  EXPECT_FALSE(d.missing_effect);
  ASSERT_GE(d.indistinguishable.size(), 2u);
  EXPECT_EQ(d.indistinguishable.front(), "temperature");
  EXPECT_NE(d.indistinguishable.back().find("drift in time"), std::string::npos);
}

TEST(Diagnose, ReportsWhereTheBaseModelFailsInWordsAndNumbers) {
  const ParameterizedModel truth = Truth({ParseEffect("quadratic-viscous")}, {{"cq_pos", 0.03}, {"cq_neg", 0.03}});
  const Measurements data = GenerateMeasurements(truth, Sweep(), 0.02, 1);
  const Diagnosis d = Diagnose(data, FrictionModel(), DiagnoseOptions{});
  const SignalStructure* positive = d.structure.Find("speed_pos");
  ASSERT_NE(positive, nullptr);
  EXPECT_TRUE(positive->significant);
  EXPECT_NE(positive->where.find("rad/s on the positive branch"), std::string::npos) << positive->where;
  ASSERT_TRUE(d.missing_effect);
  EXPECT_EQ(*d.missing_effect, "quadratic-viscous");
  ASSERT_FALSE(d.failing_regions.empty());
  for (const auto& r : d.failing_regions) EXPECT_LT(r.rms_after, r.rms_before) << r.where;
  // Skipped effects say which column they lack.
  bool lugre = false;
  for (const std::string& s : d.skipped) lugre |= s.rfind("lugre: needs the 'time' column", 0) == 0;
  EXPECT_TRUE(lugre);

  const nlohmann::json json = DiagnosisToJson(d);
  EXPECT_DOUBLE_EQ(json["base"]["rms"].get<double>(), d.current.rms);
  EXPECT_EQ(json["missing_effect"], "quadratic-viscous");
  ASSERT_EQ(json["candidates"].size(), d.candidates.size());
  for (std::size_t i = 1; i < d.candidates.size(); ++i) {
    EXPECT_LE(json["candidates"][i - 1]["held_out_rms"].get<double>(), json["candidates"][i]["held_out_rms"].get<double>());
  }
  EXPECT_EQ(json["candidates"][0]["effect"], "quadratic-viscous");
  EXPECT_TRUE(json["candidates"][0].contains("rms"));
  EXPECT_FALSE(json["remaining_structure"].get<bool>());
  EXPECT_TRUE(json["structure"]["tests"][0].contains("bins"));
}

// A rejected candidate's verdict gives the change it made in its own direction, "falls by
// x" or "rises by x" with x >= 0, and the rule it missed.
TEST(Diagnose, ARejectedCandidateSaysWhetherItsBicFellOrRose) {
  int fell = 0, rose = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Measurements data = GenerateMeasurements(PaperTable2Model(), Sweep(), 0.02, seed);
    const Diagnosis d = Diagnose(data, FrictionModel(), DiagnoseOptions{});
    ASSERT_FALSE(d.candidates.empty());
    for (const CandidateResult& c : d.candidates) {
      // Nothing is hidden, so no candidate earns its parameters' BIC penalty.
      ASSERT_LT(c.delta_bic, DiagnoseOptions{}.bic_margin) << "seed " << seed << ", " << c.name;
      (c.delta_bic >= 0.0 ? fell : rose) += 1;
      const std::string expected = (c.delta_bic >= 0.0 ? "BIC falls by " : "BIC rises by ") +
                                   FormatNumber(std::abs(c.delta_bic)) +
                                   "; it must fall by 10 or more";
      EXPECT_EQ(c.verdict, expected) << "seed " << seed << ", " << c.name;
    }
  }
  // Small falls and rises both occur over these draws, so both wordings were checked.
  EXPECT_GT(fell, 0);
  EXPECT_GT(rose, 0);
}

TEST(DiagnoseOptions, RejectBadSettings) {
  DiagnoseOptions options;
  options.folds = 1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = DiagnoseOptions{};
  options.held_out_margin = 1.0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = DiagnoseOptions{};
  options.structure.alpha = 0.0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = DiagnoseOptions{};
  options.threads = -1;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

// The candidates' fits run on threads of their own: a sweep at three payloads with drag
// and load-dependent friction hidden (three candidates, one of them named) is diagnosed
// the same, bit for bit, on one, two and three threads.
TEST(Diagnose, TheThreadCountNeverChangesTheResult) {
  const ParameterizedModel truth =
      Truth({ParseEffect("quadratic-viscous"), ParseEffect("load-dependent")},
            {{"cq_pos", 0.02}, {"cq_neg", 0.02}, {"kc_load", 0.2}, {"ks_load", 0.1}});
  const Measurements data = GenerateMeasurements(truth, Sweep({0.0, 1.0, 2.0}), 0.02, 7);
  const std::string one = DiagnosedOnThreads(data, 1);
  EXPECT_NE(one.find("\"missing_effect\":\""), std::string::npos);
  for (int threads : {2, 3}) EXPECT_EQ(DiagnosedOnThreads(data, threads), one) << threads << " threads";
}

}  // namespace
}  // namespace frictune
