#include "frictune/report/fit_json.h"

#include <gtest/gtest.h>

#include "frictune/friction/model_json.h"

namespace frictune {
namespace {

Fit Table2Fit(const FrictionModel& model = {}) {
  Fit fit;
  fit.model = model;
  fit.layout = model.Layout(DataScale{});
  const StribeckParameters p = StribeckParameters::PaperTable2();
  fit.params.assign(p.values.begin(), p.values.end());
  fit.params.resize(fit.layout.size(), 0.25);
  fit.identified.assign(fit.layout.size(), true);
  fit.bounds = fit.layout.DefaultBounds();
  return fit;
}

TEST(FitJson, HasTheContractKeysAndNullForUnidentifiedParameters) {
  Fit fit = Table2Fit();
  fit.method = "ga";
  fit.identified[StribeckParameters::kSigmaNeg] = false;
  fit.cost = 0.5;
  fit.rms = 0.1;
  fit.evaluations = 1234;
  fit.seconds = 0.25;
  const nlohmann::json json = FitToJson(fit);
  EXPECT_EQ(json.at("method"), "ga");
  EXPECT_TRUE(json.at("model").is_array());
  EXPECT_TRUE(json.at("model").empty());
  EXPECT_DOUBLE_EQ(json.at("params").at("vs_pos").get<double>(), 0.3660);
  EXPECT_TRUE(json.at("params").at("sigma_neg").is_null());
  EXPECT_DOUBLE_EQ(json.at("cost").get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(json.at("rms").get<double>(), 0.1);
  EXPECT_EQ(json.at("evaluations").get<int>(), 1234);
  EXPECT_DOUBLE_EQ(json.at("seconds").get<double>(), 0.25);
  EXPECT_EQ(json.at("units").at("sigma_pos"), "N*m*s/rad");
}

TEST(FitJson, CarriesTheStagesAndTheUncertaintyWithReasons) {
  Fit fit = Table2Fit();
  FitStage stage;
  stage.method = "ceres";
  stage.termination = "CONVERGENCE";
  stage.initial_cost = 2.0;
  stage.final_cost = 1.0;
  fit.stages.push_back(stage);
  FitUncertainty uncertainty;
  uncertainty.degrees_of_freedom = 92;
  uncertainty.parameters.resize(8);
  uncertainty.parameters[0].well_identified = true;
  uncertainty.parameters[0].standard_error = 0.1;
  uncertainty.parameters[0].lower = 6.9;
  uncertainty.parameters[0].upper = 7.3;
  uncertainty.parameters[1].reason = "on its lower bound 0";
  uncertainty.parameters[2].well_identified = true;
  uncertainty.parameters[2].note = "its 95 % interval reaches past the search box's upper bound";
  fit.uncertainty = uncertainty;
  const nlohmann::json json = FitToJson(fit);
  EXPECT_EQ(json.at("stages").at(0).at("termination"), "CONVERGENCE");
  EXPECT_DOUBLE_EQ(json.at("stages").at(0).at("initial_cost").get<double>(), 2.0);
  const nlohmann::json& parameters = json.at("uncertainty").at("parameters");
  EXPECT_DOUBLE_EQ(parameters.at("Fc_pos").at("ci95").at(1).get<double>(), 7.3);
  EXPECT_TRUE(parameters.at("Fs_pos").at("ci95").is_null());
  EXPECT_TRUE(parameters.at("Fs_pos").at("standard_error").is_null());
  EXPECT_EQ(parameters.at("Fs_pos").at("reason"), "on its lower bound 0");
  EXPECT_EQ(parameters.at("vs_pos").at("note"), uncertainty.parameters[2].note);
  EXPECT_FALSE(parameters.at("Fc_pos").contains("note"));  // only where there is one
  EXPECT_FALSE(FitToJson(Table2Fit()).contains("uncertainty"));
}

TEST(FitJson, ModelAndParametersRoundTripFromAnIdentifyObjectOrAPlainOne) {
  const FrictionModel model(ParseEffectList("position-ripple:harmonics=3,quadratic-viscous"));
  const Fit fit = Table2Fit(model);
  const nlohmann::json json = FitToJson(fit);
  // "model" is the list of effect names the contract promises; options stand apart.
  EXPECT_EQ(json.at("model"), nlohmann::json({"quadratic-viscous", "position-ripple"}));
  EXPECT_EQ(json.at("effect_options"), nlohmann::json({{"position-ripple", {{"harmonics", 3}}}}));
  const ParameterizedModel read = ParameterizedModelFromJson(json, "fit.json");
  EXPECT_TRUE(read.model == model);
  // A file written with the options in the entry itself reads the same.
  nlohmann::json inline_options = json;
  inline_options.erase("effect_options");
  inline_options["model"] = {"quadratic-viscous", "position-ripple:harmonics=3"};
  EXPECT_TRUE(ParameterizedModelFromJson(inline_options, "old.json").model == model);
  // Options of an effect the model lacks, or of the wrong type, name the key.
  nlohmann::json stray = json;
  stray["effect_options"]["temperature"] = {{"reference", 40}};
  EXPECT_THROW(ParameterizedModelFromJson(stray, "stray.json"), std::invalid_argument);
  nlohmann::json typed = json;
  typed["effect_options"]["position-ripple"]["harmonics"] = "three";
  EXPECT_THROW(ParameterizedModelFromJson(typed, "typed.json"), std::invalid_argument);
  EXPECT_EQ(read.params, fit.params);
  EXPECT_TRUE(read.notes.empty());
  // A plain object of names: the effects whose parameters it names.
  const ParameterizedModel plain = ParameterizedModelFromJson(json.at("params"), "p.json");
  EXPECT_EQ(plain.model.EffectNames(), model.EffectNames());
  EXPECT_EQ(plain.params, fit.params);
}

TEST(FitJson, AOneBranchFitReadsBackWithTheFittedBranchMirrored) {
  Fit fit = Table2Fit();
  for (int i = 4; i < 8; ++i) fit.identified[i] = false;
  const ParameterizedModel read = ParameterizedModelFromJson(FitToJson(fit), "one.json");
  for (int k = 0; k < 4; ++k) EXPECT_EQ(read.params[4 + k], fit.params[k]);
  ASSERT_EQ(read.notes.size(), 1u);
  EXPECT_NE(read.notes[0].find("negative branch was not identified"), std::string::npos);
}

TEST(FitJson, RejectsMissingOrNonNumericParameters) {
  Fit none = Table2Fit();
  none.identified.assign(8, false);
  try {
    ParameterizedModelFromJson(FitToJson(none).at("params"), "p.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("neither branch was identified"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(ParameterizedModelFromJson(nlohmann::json{{"Fc_pos", 1.0}}, "p.json"),
               std::invalid_argument);
  EXPECT_THROW(ParameterizedModelFromJson(nlohmann::json(3), "p.json"), std::invalid_argument);
  nlohmann::json bad = FitToJson(Table2Fit());
  bad["params"]["vs_pos"] = "fast";
  EXPECT_THROW(ParameterizedModelFromJson(bad, "p.json"), std::invalid_argument);
  bad = FitToJson(Table2Fit());
  bad["model"] = {"viscous-drag"};
  EXPECT_THROW(ParameterizedModelFromJson(bad, "p.json"), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
