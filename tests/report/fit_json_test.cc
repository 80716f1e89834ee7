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
