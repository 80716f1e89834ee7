#include "frictune/report/curves_json.h"

#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace frictune {
namespace {

// The positive branch written out from eq. (25), independently of FrictionModel::Torque.
double PositiveBranch(const StribeckParameters& p, double v) {
  return p[0] + (p[1] - p[0]) * std::exp(-(v / p[2]) * (v / p[2])) + p[3] * v;
}

Fit FitWith(const StribeckParameters& params) {
  Fit fit;
  fit.method = "ga";
  fit.layout = fit.model.Layout(DataScale{});
  fit.params.assign(params.values.begin(), params.values.end());
  fit.identified.assign(fit.params.size(), true);
  fit.cost_history = {3.0, 2.0, 1.0};
  return fit;
}

TEST(CurvesJson, ResidualsOfTheTrueModelOnNoiseFreeDataAreZero) {
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  const Measurements data = testing::StribeckSweep(truth, "log:0.02:5:20", 0.0, 1);
  nlohmann::json json;
  AddFitCurves(FitWith(truth), data, &json);
  ASSERT_EQ(json["curves"]["residual"].size(), data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    EXPECT_NEAR(json["curves"]["residual"][i].get<double>(), 0.0, 1e-12) << i;
  }
  EXPECT_EQ(json["cost_history"], nlohmann::json({3.0, 2.0, 1.0}));
  EXPECT_EQ(json["parameter_names"][0], "Fc_pos");
  EXPECT_EQ(json["parameter_names"][7], "sigma_neg");
}

TEST(CurvesJson, ResidualOfAViscousErrorIsThatErrorTimesSpeedOnItsBranchOnly) {
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  const Measurements data = testing::StribeckSweep(truth, "lin:0.1:4:15", 0.0, 1);
  StribeckParameters off = truth;
  off[StribeckParameters::kSigmaPos] += 0.1;
  nlohmann::json json;
  AddFitCurves(FitWith(off), data, &json);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double v = data.speed[i];
    EXPECT_NEAR(json["curves"]["residual"][i].get<double>(), v > 0 ? -0.1 * v : 0.0, 1e-12) << v;
  }
}

TEST(CurvesJson, CurveSpansEachBranchAscendingAndFollowsTheModel) {
  const StribeckParameters truth = StribeckParameters::PaperTable2();
  const Measurements data = testing::StribeckSweep(truth, "log:0.02:5:20", 0.0, 1);
  nlohmann::json json;
  AddFitCurves(FitWith(truth), data, &json);
  const nlohmann::json& positive = json["curves"]["positive"];
  const nlohmann::json& negative = json["curves"]["negative"];
  ASSERT_EQ(positive["speed"].size(), 200u);
  ASSERT_EQ(negative["speed"].size(), 200u);
  EXPECT_NEAR(positive["speed"].front().get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(positive["speed"].back().get<double>(), 5.25, 1e-12);
  EXPECT_NEAR(negative["speed"].front().get<double>(), -5.25, 1e-12);
  EXPECT_NEAR(negative["speed"].back().get<double>(), -0.01, 1e-12);
  for (std::size_t i = 0; i < 200; ++i) {
    if (i > 0) {
      EXPECT_GT(positive["speed"][i].get<double>(), positive["speed"][i - 1].get<double>());
      EXPECT_GT(negative["speed"][i].get<double>(), negative["speed"][i - 1].get<double>());
    }
    const double v = positive["speed"][i].get<double>();
    EXPECT_NEAR(positive["torque"][i].get<double>(), PositiveBranch(truth, v), 1e-12);
  }
}

TEST(CurvesJson, BranchWithoutDataHasAnEmptyCurve) {
  const Measurements data =
      testing::StribeckSweep(StribeckParameters::PaperTable2(), "0.5,1,2", 0.0, 1);
  nlohmann::json json;
  AddFitCurves(FitWith(StribeckParameters::PaperTable2()), data, &json);
  EXPECT_EQ(json["curves"]["positive"]["speed"].size(), 200u);
  EXPECT_TRUE(json["curves"]["negative"]["speed"].empty());
}

TEST(CurvesJson, MeasurementsCarryEverySignalAndTheTorqueScale) {
  Measurements data;
  data.speed = {1.0, -2.0};
  data.torque = {3.0, -5.0};
  data.signals["temperature"] = {20.0, 21.0};
  const nlohmann::json json = MeasurementsJson(data);
  EXPECT_EQ(json["speed"], nlohmann::json({1.0, -2.0}));
  EXPECT_EQ(json["torque"], nlohmann::json({3.0, -5.0}));
  EXPECT_EQ(json["temperature"], nlohmann::json({20.0, 21.0}));
  EXPECT_DOUBLE_EQ(json["mean_abs_torque"].get<double>(), 4.0);
}

}  // namespace
}  // namespace frictune
