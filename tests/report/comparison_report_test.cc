#include "frictune/report/comparison_report.h"

#include <gtest/gtest.h>

namespace frictune {
namespace {

MethodComparison TwoFits() {
  MethodComparison comparison;
  for (const auto& [method, cost] : {std::pair<const char*, double>{"ga", 0.02},
                                     std::pair<const char*, double>{"separable", 0.01}}) {
    Fit fit;
    fit.method = method;
    const StribeckParameters p = StribeckParameters::PaperTable2();
    fit.layout = FrictionModel().Layout(DataScale{});
    fit.params.assign(p.values.begin(), p.values.end());
    fit.identified.assign(8, true);
    fit.bounds = fit.layout.DefaultBounds();
    fit.identified[StribeckParameters::kSigmaNeg] = std::string(method) == "ga";
    fit.cost = cost;
    comparison.fits.push_back(fit);
  }
  comparison.best = 1;
  return comparison;
}

TEST(ComparisonReport, TableShowsEveryMethodAndHowFarItIsAboveTheBest) {
  const std::string table = FormatComparisonTable(TwoFits());
  EXPECT_NE(table.find("separable *"), std::string::npos);
  EXPECT_NE(table.find("J_e above best"), std::string::npos);
  EXPECT_NE(table.find("+1"), std::string::npos);  // ga's J_e is twice the best
  EXPECT_NE(table.find("best"), std::string::npos);
  EXPECT_NE(table.find("(no data)"), std::string::npos);
  EXPECT_NE(table.find("vs_neg [rad/s]"), std::string::npos);
}

TEST(ComparisonReport, JsonHasAFitsListOfIdentifyObjects) {
  const nlohmann::json json = ComparisonToJson(TwoFits());
  ASSERT_EQ(json.at("fits").size(), 2u);
  for (const auto& fit : json.at("fits")) {
    for (const char* key : {"method", "params", "cost", "rms", "evaluations", "seconds"}) {
      EXPECT_TRUE(fit.contains(key)) << key;
    }
  }
  EXPECT_EQ(json.at("best"), "separable");
  EXPECT_DOUBLE_EQ(json.at("fits").at(0).at("cost_above_best").get<double>(), 1.0);
}

}  // namespace
}  // namespace frictune
