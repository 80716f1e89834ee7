#include "frictune/diagnose/lugre_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "frictune/diagnose/model_score.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/separable_identifier.h"
#include "hidden_effect_data.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::ReversalLog;
using testing::Truth;

constexpr double kNoise = 0.02;
constexpr double kSigma0 = 2000.0, kSigma1 = 4.0;

// A reversal log with LuGre hidden, the static (base) fit of it, and the LuGre model.
struct LugreCase {
  explicit LugreCase(double duration) {
    data = GenerateMeasurements(Truth({ParseEffect("lugre")}, {{"sigma0", kSigma0}, {"sigma1", kSigma1}}),
                                ReversalLog(duration), kNoise, 7);
    scale = ScaleOf(data);
    model = FrictionModel({ParseEffect("lugre")});
    model.AdaptTo(scale);
    prepared = PrepareModelData(data, model);
    bounds = DefaultBounds(model, scale);
    IdentifyProblem problem;
    problem.data = &prepared;
    problem.model.AdaptTo(scale);
    problem.bounds = DefaultBounds(problem.model, scale);
    static_fit = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(problem);
  }
  double Rms(const std::vector<double>& params) const {
    return std::sqrt(2.0 * ModelObjective(model, prepared).Cost(params.data()) / prepared.size());
  }
  Measurements data;
  DataScale scale;
  FrictionModel model;
  ModelData prepared;
  ParameterBounds bounds;
  Fit static_fit;
};

// The reason for the search: one local fit from the static fit, LuGre's stiffness in the
// middle of its box, stays far above the noise; the search reaches the noise and the
// hidden stiffness and damping.
TEST(LugreStart, ReachesTheHiddenBristlesWhereOneLocalFitDoesNot) {
  const LugreCase c(4.0);
  ASSERT_GT(c.static_fit.rms, 20.0 * kNoise);  // the bristles are there to be found
  IdentifyProblem problem;
  problem.data = &c.prepared;
  problem.model = c.model;
  problem.bounds = c.bounds;
  const std::vector<double> seeded = SeededStart(c.model, c.scale, c.bounds, c.static_fit);
  problem.start = &seeded;
  const Fit local = CeresIdentifier(CeresIdentifier::Options{}).Identify(problem);
  EXPECT_GT(local.rms, 5.0 * kNoise);

  const LugreStart start = FindLugreStart(c.prepared, c.model, c.scale, c.bounds, c.static_fit);
  EXPECT_EQ(start.rows, c.prepared.size());
  EXPECT_LT(c.Rms(start.params), 1.1 * kNoise) << start.method;
  const int s0 = c.model.OffsetOf(EffectKind::kLugre);
  // Standard errors here are about 0.5 % of sigma0 and 7 % of sigma1.
  EXPECT_NEAR(start.params[s0], kSigma0, 0.03 * kSigma0);
  EXPECT_NEAR(start.params[s0 + 1], kSigma1, 0.3 * kSigma1);
}

// On the triangle wave the speed grows at a = 4 * 1 rad/s * 0.5 Hz = 2 rad/s^2 from each
// zero crossing, so the travel since it is v^2 / (2 a), up to the rectangle rule's error
// of one sample's travel.
TEST(TravelSinceReversal, IsTheDistanceSinceTheSpeedChangedSign) {
  const ModelData data = PrepareModelData(GenerateMeasurements(PaperTable2Model(), ReversalLog(4.0), 0.0, 1),
                                          FrictionModel());
  const ReversalTravel travel = TravelSinceReversal(data);
  int reversals = 0, checked = 0;
  for (std::size_t i = 1; i < data.size(); ++i) {
    const double v = data.samples[i].speed, previous = data.samples[i - 1].speed;
    if ((v > 0.0) != (previous > 0.0)) {
      ++reversals;
      EXPECT_EQ(travel.since[i], i);
      EXPECT_EQ(travel.travel[i], 0.0);
    } else if (std::abs(v) > std::abs(previous)) {  // accelerating away from the crossing
      const double step = std::abs(v) * (data.samples[i].time - data.samples[i - 1].time);
      EXPECT_NEAR(travel.travel[i], v * v / (2.0 * 2.0), step) << "row " << i;
      ++checked;
    }
  }
  EXPECT_EQ(reversals, 4);  // at 0.5, 1.5, 2.5 and 3.5 s
  EXPECT_GT(checked, 400);
}

TEST(LugreStart, IsDeterministicAndRefusesAModelWithoutLugre) {
  const LugreCase c(4.0);
  const LugreStart a = FindLugreStart(c.prepared, c.model, c.scale, c.bounds, c.static_fit, 2);
  const LugreStart b = FindLugreStart(c.prepared, c.model, c.scale, c.bounds, c.static_fit, 2);
  EXPECT_EQ(a.params, b.params);
  EXPECT_EQ(a.method, b.method);
  EXPECT_THROW(FindLugreStart(c.prepared, c.static_fit.model, c.scale, c.static_fit.bounds, c.static_fit),
               std::invalid_argument);
  EXPECT_THROW(FindLugreStart(c.prepared, c.model, c.scale, c.bounds, c.static_fit, 0), std::invalid_argument);
}

// On a long log the search runs on 3,000 rows in contiguous blocks; Ceres from its
// result on every row (what the diagnosis does) reaches the noise and the hidden stiffness.
TEST(LugreStart, SearchesALongLogOnContiguousBlocks) {
  if (testing::kSanitized) GTEST_SKIP() << "a long log; the optimised build runs it";
  const LugreCase c(40.0);  // 10,000 rows
  const LugreStart start = FindLugreStart(c.prepared, c.model, c.scale, c.bounds, c.static_fit);
  EXPECT_EQ(start.rows, 3000u);
  IdentifyProblem problem;
  problem.data = &c.prepared;
  problem.model = c.model;
  problem.bounds = c.bounds;
  problem.start = &start.params;
  const Fit fit = CeresIdentifier(CeresIdentifier::Options{}).Identify(problem);
  EXPECT_LT(fit.rms, 1.1 * kNoise) << start.method;
  EXPECT_NEAR(fit.params[c.model.OffsetOf(EffectKind::kLugre)], kSigma0, 0.03 * kSigma0);
}

}  // namespace
}  // namespace frictune
