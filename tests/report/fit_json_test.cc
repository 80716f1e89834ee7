#include "frictune/report/fit_json.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

TEST(FitJson, HasTheContractKeysAndNullForUnidentifiedParameters) {
  Fit fit;
  fit.method = "ga";
  fit.params = StribeckParameters::PaperTable2();
  fit.identified.fill(true);
  fit.identified[StribeckParameters::kSigmaNeg] = false;
  fit.cost = 0.5;
  fit.rms = 0.1;
  fit.evaluations = 1234;
  fit.seconds = 0.25;
  const nlohmann::json json = FitToJson(fit);
  EXPECT_EQ(json.at("method"), "ga");
  EXPECT_DOUBLE_EQ(json.at("params").at("vs_pos").get<double>(), 0.3660);
  EXPECT_TRUE(json.at("params").at("sigma_neg").is_null());
  EXPECT_DOUBLE_EQ(json.at("cost").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(json.at("rms").get<double>(), 0.1);
  EXPECT_EQ(json.at("evaluations").get<int>(), 1234);
  EXPECT_DOUBLE_EQ(json.at("seconds").get<double>(), 0.25);
  EXPECT_EQ(json.at("units").at("sigma_pos"), "N*m*s/rad");
}

TEST(FitJson, CarriesTheStagesAndTheUncertaintyWithReasons) {
  Fit fit;
  fit.identified.fill(true);
  FitStage stage;
  stage.method = "ceres";
  stage.termination = "CONVERGENCE";
  stage.initial_cost = 2.0;
  stage.final_cost = 1.0;
  fit.stages.push_back(stage);
  FitUncertainty uncertainty;
  uncertainty.degrees_of_freedom = 92;
  uncertainty.parameters[0].well_identified = true;
  uncertainty.parameters[0].standard_error = 0.1;
  uncertainty.parameters[0].lower = 6.9;
  uncertainty.parameters[0].upper = 7.3;
  uncertainty.parameters[1].reason = "on its lower bound 0";
  fit.uncertainty = uncertainty;
  const nlohmann::json json = FitToJson(fit);
  EXPECT_EQ(json.at("stages").at(0).at("termination"), "CONVERGENCE");
  EXPECT_DOUBLE_EQ(json.at("stages").at(0).at("initial_cost").get<double>(), 2.0);
  const nlohmann::json& parameters = json.at("uncertainty").at("parameters");
  EXPECT_DOUBLE_EQ(parameters.at("Fc_pos").at("ci95").at(1).get<double>(), 7.3);
  EXPECT_TRUE(parameters.at("Fs_pos").at("ci95").is_null());
  EXPECT_TRUE(parameters.at("Fs_pos").at("standard_error").is_null());
  EXPECT_EQ(parameters.at("Fs_pos").at("reason"), "on its lower bound 0");
  EXPECT_FALSE(FitToJson(Fit{}).contains("uncertainty"));
}

TEST(FitJson, ParametersRoundTripFromAnIdentifyObjectOrAPlainOne) {
  Fit fit;
  fit.params = StribeckParameters::PaperTable2();
  fit.identified.fill(true);
  const nlohmann::json json = FitToJson(fit);
  EXPECT_EQ(StribeckParametersFromJson(json, "fit.json").values, fit.params.values);
  EXPECT_EQ(StribeckParametersFromJson(json.at("params"), "p.json").values, fit.params.values);
}

TEST(FitJson, RejectsMissingOrNonNumericParameters) {
  nlohmann::json params = FitToJson(Fit{}).at("params");  // all null: none identified
  try {
    StribeckParametersFromJson(params, "p.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()), "p.json: parameter 'Fc_pos' is null, not a finite number");
  }
  params = {{"Fc_pos", 1.0}};
  EXPECT_THROW(StribeckParametersFromJson(params, "p.json"), std::invalid_argument);
  EXPECT_THROW(StribeckParametersFromJson(nlohmann::json(3), "p.json"), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
