#include "frictune/identify/uncertainty.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>

#include "frictune/friction/synthetic.h"
#include "frictune/identify/separable_identifier.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/model_derivatives.h"
#include "frictune/identify/objective.h"
#include "test_problems.h"

namespace frictune {
namespace {

ParameterBounds BoundsOf(const Measurements& data, const std::vector<std::string>& set = {}) {
  return DefaultBounds(FrictionModel(), ScaleOf(data), set);
}

Fit FitExactly(const Measurements& data, const ParameterBounds& bounds) {
  const ModelData prepared = PrepareModelData(data, FrictionModel());
  IdentifyProblem problem;
  problem.data = &prepared;
  problem.bounds = bounds;
  return SeparableIdentifier({}).Identify(problem);
}

FitUncertainty Estimate(const Measurements& data, const std::vector<double>& params,
                        const ParameterBounds& bounds) {
  return EstimateUncertainty(FrictionModel(), PrepareModelData(data, FrictionModel()), params,
                             bounds);
}

// The paper's Table 2 curve, measured at `speeds`, with noise sd 0.02 N*m.
Measurements Sweep(const std::string& speeds, std::uint64_t seed) {
  return testing::StribeckSweep(StribeckParameters::PaperTable2(), speeds, 0.02, seed);
}

const std::vector<std::string>& Names() {
  static const std::vector<std::string> names = FrictionModel().ParameterNames();
  return names;
}

// Over 50 noise draws a 95 % interval should miss the truth about 2.5 times; at least
// 43 of 50 covered (86 %) would fail by chance with probability below 0.2 % for exact
// 95 % intervals, so a failure means the intervals are too narrow.
TEST(Uncertainty, NinetyFivePercentIntervalsCoverTheTruthInAtLeast85PercentOfDraws) {
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  std::array<int, StribeckParameters::kSize> covered{};
  double mean_variance = 0.0;
  constexpr int kDraws = 50;
  for (int seed = 1; seed <= kDraws; ++seed) {
    const Measurements data = Sweep("log:0.02:5:50", 1000 + seed);
    const ParameterBounds bounds = BoundsOf(data);
    const Fit fit = FitExactly(data, bounds);
    const FitUncertainty u = Estimate(data, fit.params, bounds);
    EXPECT_EQ(u.degrees_of_freedom, 92);
    mean_variance += u.residual_variance / kDraws;
    for (int i = 0; i < StribeckParameters::kSize; ++i) {
      const ParameterUncertainty& p = u.parameters[i];
      EXPECT_TRUE(p.well_identified) << Names()[i] << ": " << p.reason;
      if (p.well_identified && p.lower <= truth[i] && truth[i] <= p.upper) ++covered[i];
    }
  }
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    EXPECT_GE(covered[i], 43) << Names()[i] << " covered " << covered[i]
                              << " of " << kDraws;
  }
  // s^2 estimates the noise variance 0.02^2; its mean over 50 draws is within 10 %.
  EXPECT_NEAR(mean_variance, 0.0004, 0.00004);
}

TEST(Uncertainty, FlagsABranchMeasuredOnlyAtHighSpeedsAsPoorlyIdentified) {
  // Positive speeds from 2 to 5 rad/s only: the Stribeck dip (vs_pos = 0.37 rad/s) has died
  // out there, so the branch's four parameters are not all pinned down (the fit explains
  // the noise with some other dip); the well-measured negative branch is fine.
  const Measurements data = Sweep("-5,-3,-2,-1.5,-1,-0.7,-0.5,-0.3,-0.2,-0.1,-0.05,-0.02,"
                                  "2,2.5,3,3.5,4,4.5,5",
                                  1);
  const ParameterBounds bounds = BoundsOf(data);
  const FitUncertainty u = Estimate(data, FitExactly(data, bounds).params, bounds);
  int flagged = 0;
  for (int i = 0; i < 4; ++i) {
    if (!u.parameters[i].well_identified) {
      ++flagged;
      EXPECT_FALSE(u.parameters[i].reason.empty());
    }
  }
  EXPECT_GE(flagged, 1);
  for (int i = 4; i < 8; ++i) {
    EXPECT_TRUE(u.parameters[i].well_identified)
        << Names()[i] << ": " << u.parameters[i].reason;
  }
}

TEST(Uncertainty, FlagsABranchWithNoMoreSpeedsThanParameters) {
  const Measurements data = Sweep("log:0.02:5:20", 2);
  Measurements few = testing::Branch(data, -1.0);
  for (double v : {0.05, 0.3, 1.0, 4.0}) {
    few.speed.push_back(v);
    few.torque.push_back(testing::BaseTorque(StribeckParameters::PaperTable2().data(), v));
  }
  const ParameterBounds bounds = BoundsOf(few);
  const FitUncertainty u = Estimate(few, FitExactly(few, bounds).params, bounds);
  for (int i = 0; i < 4; ++i) {
    EXPECT_FALSE(u.parameters[i].well_identified);
    EXPECT_NE(u.parameters[i].reason.find("only 4 distinct speeds"), std::string::npos)
        << u.parameters[i].reason;
  }
}

TEST(Uncertainty, FlagsAParameterOnABoundAndABranchWithoutData) {
  const Measurements data = testing::Branch(Sweep("log:0.02:5:50", 3), 1.0);
  const ParameterBounds bounds = BoundsOf(data, {"sigma_pos=0:0.9"});  // the truth is 0.946
  const Fit fit = FitExactly(data, bounds);
  const FitUncertainty u = Estimate(data, fit.params, bounds);
  const ParameterUncertainty& sigma = u.parameters[StribeckParameters::kSigmaPos];
  EXPECT_FALSE(sigma.well_identified);
  EXPECT_NE(sigma.reason.find("on its upper bound 0.9"), std::string::npos) << sigma.reason;
  EXPECT_EQ(u.degrees_of_freedom, 50 - 3);
  // The others' standard errors are conditional on sigma_pos held at its bound:
  // s^2 (J_f^T J_f)^-1 over the three free columns, computed here with Eigen.
  const Eigen::MatrixXd jacobian = ModelDerivatives(FrictionModel(), PrepareModelData(data, FrictionModel()))
                                       .ResidualJacobian(fit.params.data());
  Eigen::MatrixXd free(jacobian.rows(), 3);
  free << jacobian.col(0), jacobian.col(1), jacobian.col(2);
  const Eigen::MatrixXd covariance =
      u.residual_variance * (free.transpose() * free).inverse();
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(u.parameters[k].well_identified) << u.parameters[k].reason;
    EXPECT_NEAR(u.parameters[k].standard_error, std::sqrt(covariance(k, k)),
                1e-6 * std::sqrt(covariance(k, k)));
  }
  for (int i = 4; i < 8; ++i) {
    EXPECT_NE(u.parameters[i].reason.find("no data"), std::string::npos);
  }
}

// The same fit judged in a box that cuts through two intervals: sigma_pos's upper bound
// and vs_pos's data-scaled lower bound inside their intervals, neither at the value. Both
// keep the intervals of the wide box and get a note naming the bound; the others do not.
TEST(Uncertainty, NotesAnIntervalThatReachesPastABoundOfTheBox) {
  const Measurements data = Sweep("log:0.02:5:50", 5);
  const ParameterBounds wide = BoundsOf(data);
  const Fit fit = FitExactly(data, wide);
  const FitUncertainty free = Estimate(data, fit.params, wide);
  for (const ParameterUncertainty& p : free.parameters) {
    ASSERT_TRUE(p.well_identified) << p.reason;
    EXPECT_TRUE(p.note.empty()) << p.note;
  }
  const int sigma = StribeckParameters::kSigmaPos, vs = StribeckParameters::kVsPos;
  ParameterBounds cut = wide;
  cut.upper[sigma] = fit.params[sigma] + 0.5 * (free.parameters[sigma].upper - fit.params[sigma]);
  cut.lower[vs] = fit.params[vs] - 0.5 * (fit.params[vs] - free.parameters[vs].lower);
  const FitUncertainty u = Estimate(data, fit.params, cut);
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const ParameterUncertainty& p = u.parameters[i];
    ASSERT_TRUE(p.well_identified) << Names()[i] << ": " << p.reason;
    EXPECT_DOUBLE_EQ(p.lower, free.parameters[i].lower) << Names()[i];
    EXPECT_DOUBLE_EQ(p.upper, free.parameters[i].upper) << Names()[i];
    if (i == sigma || i == vs) continue;
    EXPECT_TRUE(p.note.empty()) << Names()[i] << ": " << p.note;
  }
  EXPECT_NE(u.parameters[sigma].note.find("search box's upper bound"), std::string::npos)
      << u.parameters[sigma].note;
  EXPECT_NE(u.parameters[vs].note.find("search box's lower bound"), std::string::npos)
      << u.parameters[vs].note;
}

TEST(Uncertainty, NamesTheParametersOfARankDeficientBranchAndEstimatesTheOthers) {
  // A Stribeck speed far below its box puts the dip below every measured speed:
  // exp(-(v/vs)^2) vanishes at all rows, so Fs_pos and vs_pos have no effect on the fit.
  const Measurements data = Sweep("log:0.02:5:50", 4);
  const ParameterBounds bounds = BoundsOf(data);
  std::vector<double> params = FitExactly(data, bounds).params;
  params[StribeckParameters::kVsPos] = 0.5 * bounds.lower[StribeckParameters::kVsPos] +
                                       0.5 * 0.003;
  const FitUncertainty u = Estimate(data, params, bounds);
  // Fs_pos's and vs_pos's columns, both exp(-(v/vs)^2) times factors smooth in v, are
  // dominated by the slowest row and point the same way once scaled to unit norm: the data
  // see seven independent directions among the eight parameters, so the residual variance
  // divides by N - 7, not N - 8.
  const double cost = ModelObjective(FrictionModel(), PrepareModelData(data, FrictionModel()))
                          .Cost(params.data());
  EXPECT_EQ(u.degrees_of_freedom, 100 - 7);
  EXPECT_NEAR(u.residual_variance, 2.0 * cost / 93, 1e-12 * cost);
  for (int i : {StribeckParameters::kFsPos, StribeckParameters::kVsPos}) {
    const std::string& reason = u.parameters[i].reason;
    EXPECT_FALSE(u.parameters[i].well_identified) << Names()[i];
    EXPECT_NE(reason.find("rank deficient"), std::string::npos) << Names()[i] << ": " << reason;
    EXPECT_NE(reason.find(Names()[i]), std::string::npos) << reason;
    EXPECT_NE(reason.find(", below 1e-14;"), std::string::npos) << reason;
  }
  // The branch's Coulomb level and viscous slope are still seen by the data: their
  // standard errors are those of the two columns alone, s^2 (J_f^T J_f)^-1, with Fs_pos
  // and vs_pos held fixed.
  const Eigen::MatrixXd jacobian =
      ModelDerivatives(FrictionModel(), PrepareModelData(data, FrictionModel()))
          .ResidualJacobian(params.data());
  Eigen::MatrixXd free(jacobian.rows(), 2);
  free << jacobian.col(StribeckParameters::kFcPos), jacobian.col(StribeckParameters::kSigmaPos);
  const Eigen::MatrixXd covariance = u.residual_variance * (free.transpose() * free).inverse();
  const int kept[2] = {StribeckParameters::kFcPos, StribeckParameters::kSigmaPos};
  for (int k = 0; k < 2; ++k) {
    const ParameterUncertainty& p = u.parameters[kept[k]];
    ASSERT_TRUE(p.well_identified) << Names()[kept[k]] << ": " << p.reason;
    EXPECT_NEAR(p.standard_error, std::sqrt(covariance(k, k)), 1e-6 * std::sqrt(covariance(k, k)));
  }
}

// Whether a parameter is identified cannot depend on the units of the torque: the same
// sweep (speeds to 40 rad/s) in N*m and in units of 0.1 mN*m (the size of a small
// drive's friction, measured at the motor), where the drag term's Jacobian column is
// about 10^7 times the Stribeck exponent's, gets the same flags, and standard errors
// scaled with the unit.
TEST(Uncertainty, TheFlagsDoNotDependOnTheTorqueUnit) {
  const FrictionModel model(ParseEffectList("stribeck-exponent,quadratic-viscous"));
  Measurements newton_metres = Sweep("log:0.02:40:50", 6);
  Measurements small = newton_metres;
  for (double& torque : small.torque) torque *= 1e-4;
  // Parameters of N*m (Coulomb and static levels, viscous and drag coefficients) scale
  // with the torque; the Stribeck speeds and exponents do not.
  std::vector<double> params = testing::Table2Vector();
  params.insert(params.end(), {2.0, 2.0, 0.0, 0.0});
  std::vector<double> unit(params.size(), 1.0);
  for (int i : {0, 1, 3, 4, 5, 7, 10, 11}) unit[i] = 1e-4;
  std::vector<double> scaled = params;
  for (std::size_t i = 0; i < params.size(); ++i) scaled[i] *= unit[i];
  const FitUncertainty a = EstimateUncertainty(model, PrepareModelData(newton_metres, model), params,
                                               DefaultBounds(model, ScaleOf(newton_metres)));
  const FitUncertainty b = EstimateUncertainty(model, PrepareModelData(small, model), scaled,
                                               DefaultBounds(model, ScaleOf(small)));
  const std::vector<std::string> names = model.ParameterNames();
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(a.parameters[i].well_identified, b.parameters[i].well_identified)
        << names[i] << ": " << a.parameters[i].reason << " / " << b.parameters[i].reason;
    if (a.parameters[i].well_identified && b.parameters[i].well_identified) {
      const double ratio = b.parameters[i].standard_error / a.parameters[i].standard_error;
      EXPECT_NEAR(ratio, unit[i], 1e-6 * unit[i]) << names[i];
    }
  }
  // Every parameter is identified, the exponents and drag coefficients included.
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_TRUE(b.parameters[i].well_identified) << names[i] << ": " << b.parameters[i].reason;
  }
}

// Ten rows, five speeds a branch, and ten independent parameters (the base eight and two
// load coefficients shared by the branches, the payload varying): no degrees of freedom
// remain to estimate the noise, so nothing is reported as identified.
TEST(Uncertainty, FlagsEveryParameterWhenNoDegreesOfFreedomRemain) {
  Measurements data = Sweep("-4,-2,-1,-0.3,-0.05,0.05,0.3,1,2,4", 7);
  data.signals["load"] = {0.0, 1.0, 0.5, 1.5, 2.0, 0.0, 1.0, 0.5, 1.5, 2.0};
  const FrictionModel model(ParseEffectList("load-dependent"));
  const ModelData prepared = PrepareModelData(data, model);
  const StribeckParameters base = StribeckParameters::PaperTable2();
  std::vector<double> params(base.values.begin(), base.values.end());
  params.insert(params.end(), {0.2, 0.1});
  const FitUncertainty u =
      EstimateUncertainty(model, prepared, params, DefaultBounds(model, ScaleOf(data)));
  EXPECT_EQ(u.degrees_of_freedom, 0);
  ASSERT_EQ(u.parameters.size(), 10u);
  for (const ParameterUncertainty& p : u.parameters) {
    EXPECT_FALSE(p.well_identified);
    EXPECT_NE(p.reason.find("no degrees of freedom"), std::string::npos) << p.reason;
  }
}

// A parameter vector no fit returns (vs_pos not a number) must not break the estimate:
// the branch whose derivatives are not finite is flagged in words, and nothing is
// reported as identified when the residual variance itself is not a number.
TEST(Uncertainty, FlagsParametersWhoseDerivativesAreNotFinite) {
  const Measurements data = Sweep("log:0.02:5:50", 5);
  const ParameterBounds bounds = BoundsOf(data);
  std::vector<double> params = FitExactly(data, bounds).params;
  params[StribeckParameters::kVsPos] = std::numeric_limits<double>::quiet_NaN();
  const FitUncertainty u = Estimate(data, params, bounds);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NE(u.parameters[i].reason.find("not finite"), std::string::npos)
        << Names()[i] << ": " << u.parameters[i].reason;
  }
  for (int i = 0; i < 8; ++i) {
    EXPECT_FALSE(u.parameters[i].well_identified) << Names()[i];
    EXPECT_FALSE(u.parameters[i].reason.empty()) << Names()[i];
  }
}

TEST(Uncertainty, FlagsATemperatureCoefficientOnDataAtOneTemperatureInWords) {
  Measurements data = Sweep("log:0.02:5:50", 5);
  data.signals["temperature"].assign(data.size(), 30.0);
  FrictionModel model(ParseEffectList("temperature"));
  model.AdaptTo(ScaleOf(data));
  const ModelData prepared = PrepareModelData(data, model);
  const ParameterBounds bounds = DefaultBounds(model, ScaleOf(data));
  std::vector<double> params = testing::Table2Vector();
  params.insert(params.end(), {0.0, 0.0});
  const FitUncertainty u = EstimateUncertainty(model, prepared, params, bounds);
  for (int i : {8, 9}) {
    EXPECT_FALSE(u.parameters[i].well_identified);
    EXPECT_NE(u.parameters[i].reason.find("a single temperature (30)"), std::string::npos)
        << u.parameters[i].reason;
  }
  // The base parameters are still estimated, the coefficients held at zero.
  EXPECT_TRUE(u.parameters[0].well_identified) << u.parameters[0].reason;
}

// LuGre's damping may be zero (ParameterSpec::may_be_zero): at a tiny true value its
// interval is far wider than the value, and it is judged by that interval alone, as an
// effect's coefficient is, while the stiffness, which cannot vanish, is still held to its
// value.
TEST(Uncertainty, JudgesADampingThatMayBeZeroByItsIntervalAlone) {
  SyntheticMotion motion;
  motion.kind = SyntheticMotion::Kind::kReversals;
  motion.peak_speed = 2.0;
  motion.frequency = 1.0;
  motion.duration = 1.5;
  motion.sample_time = 5e-3;
  ParameterizedModel truth = WithHiddenEffects(
      PaperTable2Model(), {ParseHiddenEffect("lugre:sigma0=3000,sigma1=0.001")}, SizesOf(motion));
  const Measurements data = GenerateMeasurements(truth, motion, 0.02, 11);
  const ModelData prepared = PrepareModelData(data, truth.model);
  const FitUncertainty u = EstimateUncertainty(
      truth.model, prepared, truth.params, DefaultBounds(truth.model, ScaleOf(data)));
  const ParameterLayout layout = truth.model.Layout(DataScale{});
  const ParameterUncertainty& damping = u.parameters[layout.IndexOf("sigma1")];
  ASSERT_TRUE(std::isfinite(damping.standard_error));
  EXPECT_GT(damping.standard_error, 0.001);  // the interval is wider than the value
  EXPECT_TRUE(damping.well_identified) << damping.reason;
  EXPECT_LE(damping.lower, 0.0);
  // Below 0, its interval passes the box's lower bound, but that bound is the physics.
  EXPECT_TRUE(damping.note.empty()) << damping.note;
  EXPECT_TRUE(u.parameters[layout.IndexOf("sigma0")].well_identified);
}

}  // namespace
}  // namespace frictune
