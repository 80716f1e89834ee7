#include "frictune/fleet/drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace frictune {
namespace {

// A fit JSON with the given value and standard error per parameter (se < 0: none).
nlohmann::json Fit(const std::map<std::string, std::pair<double, double>>& params) {
  nlohmann::json json = {{"params", nlohmann::json::object()},
                         {"uncertainty", {{"parameters", nlohmann::json::object()}}}};
  for (const auto& [name, estimate] : params) {
    json["params"][name] = estimate.first;
    json["uncertainty"]["parameters"][name] = {
        {"standard_error",
         estimate.second < 0 ? nlohmann::json(nullptr) : nlohmann::json(estimate.second)}};
  }
  return json;
}

TEST(ComputeDrift, ZIsTheChangeOverTheCombinedStandardError) {
  const auto current = EstimatesFromFitJson(Fit({{"Fc_pos", {1.3, 0.03}}}), "now");
  const auto reference = EstimatesFromFitJson(Fit({{"Fc_pos", {1.0, 0.04}}}), "ref");
  const auto drift = ComputeDrift(current, reference, DriftOptions{});
  const ParameterDrift& d = drift.at("Fc_pos");
  EXPECT_DOUBLE_EQ(d.change, 0.3);
  EXPECT_DOUBLE_EQ(d.relative, 0.3);
  EXPECT_DOUBLE_EQ(d.z, 0.3 / 0.05);  // sqrt(0.03^2 + 0.04^2) = 0.05
  EXPECT_TRUE(d.flagged);
}

TEST(ComputeDrift, FlagsOnlyAChangeThatIsBothSignificantAndLarge) {
  const auto reference =
      EstimatesFromFitJson(Fit({{"small", {10.0, 0.001}}, {"noisy", {1.0, 0.5}}}), "ref");
  // small: 2 % up at z = 0.2 / sqrt(2e-6) = 141; noisy: 50 % up at z = 0.5 / 0.707 = 0.71.
  const auto current =
      EstimatesFromFitJson(Fit({{"small", {10.2, 0.001}}, {"noisy", {1.5, 0.5}}}), "now");
  const auto drift = ComputeDrift(current, reference, DriftOptions{});
  EXPECT_GT(drift.at("small").z, 100.0);
  EXPECT_FALSE(drift.at("small").flagged);
  EXPECT_LT(drift.at("noisy").z, 1.0);
  EXPECT_FALSE(drift.at("noisy").flagged);
  DriftOptions tight;
  tight.relative_threshold = 0.01;
  EXPECT_TRUE(ComputeDrift(current, reference, tight).at("small").flagged);
  tight.z_threshold = 0.5;
  EXPECT_TRUE(ComputeDrift(current, reference, tight).at("noisy").flagged);
}

TEST(ComputeDrift, NeverFlagsAParameterWithoutStandardErrors) {
  const auto reference = EstimatesFromFitJson(Fit({{"vs_pos", {0.3, -1.0}}}), "ref");
  const auto current = EstimatesFromFitJson(Fit({{"vs_pos", {0.9, 0.01}}}), "now");
  const ParameterDrift d = ComputeDrift(current, reference, DriftOptions{}).at("vs_pos");
  EXPECT_DOUBLE_EQ(d.change, 0.6);
  EXPECT_TRUE(std::isnan(d.z));
  EXPECT_FALSE(d.flagged);
}

TEST(ComputeDrift, SkipsParametersMissingFromEitherFitOrNull) {
  nlohmann::json reference = Fit({{"a", {1.0, 0.1}}, {"b", {1.0, 0.1}}});
  reference["params"]["b"] = nullptr;
  const auto current =
      EstimatesFromFitJson(Fit({{"a", {1.0, 0.1}}, {"b", {2.0, 0.1}}, {"c", {3.0, 0.1}}}), "now");
  const auto drift = ComputeDrift(current, EstimatesFromFitJson(reference, "ref"), DriftOptions{});
  EXPECT_EQ(drift.size(), 1u);
  EXPECT_EQ(drift.count("a"), 1u);
}

TEST(ComputeDrift, ARiseFromZeroIsAnInfiniteRelativeChange) {
  const auto drift =
      ComputeDrift(EstimatesFromFitJson(Fit({{"sigma", {0.5, 0.01}}}), "now"),
                   EstimatesFromFitJson(Fit({{"sigma", {0.0, 0.01}}}), "ref"), DriftOptions{});
  EXPECT_EQ(drift.at("sigma").relative, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(drift.at("sigma").flagged);
}

TEST(EstimatesFromFitJson, ReadsABatchRecordThroughItsResultAndRoundTrips) {
  const nlohmann::json record = {{"kind", "frictune-fleet-record"},
                                 {"result", Fit({{"Fc_pos", {7.0, 0.02}}})}};
  const ParameterEstimates estimates = EstimatesFromFitJson(record, "record.json");
  EXPECT_EQ(estimates.value.at("Fc_pos"), 7.0);
  EXPECT_EQ(estimates.standard_error.at("Fc_pos"), 0.02);
  const ParameterEstimates back = EstimatesFromFitJson(EstimatesToJson(estimates), "round trip");
  EXPECT_EQ(back.value, estimates.value);
  EXPECT_EQ(back.standard_error, estimates.standard_error);
}

// A diagnosed model (diagnose's `base`) lists its standard errors per parameter.
TEST(EstimatesFromFitJson, ReadsTheStandardErrorsOfADiagnosedModel) {
  const nlohmann::json base = {
      {"params", {{"Fc_pos", 7.0}, {"vs_pos", 0.1}}},
      {"parameters",
       {{{"name", "Fc_pos"}, {"value", 7.0}, {"standard_error", 0.02}},
        {{"name", "vs_pos"}, {"value", 0.1}, {"standard_error", nullptr}}}}};
  const ParameterEstimates estimates = EstimatesFromFitJson(base, "diagnosis.json");
  EXPECT_EQ(estimates.standard_error.at("Fc_pos"), 0.02);
  EXPECT_TRUE(std::isnan(estimates.standard_error.at("vs_pos")));
}

TEST(EstimatesFromFitJson, NamesTheSourceOfABadFit) {
  try {
    EstimatesFromFitJson(nlohmann::json{{"rms", 1.0}}, "old.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "old.json: no 'params' object (expected an identify JSON)");
  }
  EXPECT_THROW(EstimatesFromFitJson(nlohmann::json{{"params", {{"Fc_pos", "high"}}}}, "x"),
               std::invalid_argument);
  // A batch record of a failed joint is named as one, with its error.
  try {
    EstimatesFromFitJson(nlohmann::json{{"result", nullptr}, {"error", "j7.csv: cannot open file"}},
                         "ref/j7.json");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "ref/j7.json: a record whose analysis failed, so it has no fit to compare with "
              "(j7.csv: cannot open file)");
  }
}

TEST(DriftOptions, RejectsNegativeThresholds) {
  DriftOptions options;
  options.z_threshold = -1.0;
  EXPECT_THROW(options.Validate(), std::invalid_argument);
  options = DriftOptions{};
  options.relative_threshold = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(options.Validate(), std::invalid_argument);
}

}  // namespace
}  // namespace frictune
