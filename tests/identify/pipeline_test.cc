#include "frictune/identify/pipeline.h"

#include <gtest/gtest.h>

#include "frictune/identify/model_data.h"
#include "test_problems.h"

namespace frictune {
namespace {

using testing::RelativeDifference;

// A GA of 2000 generations (a fifth of the paper's), enough to land in the global basin
// that the refinement then finishes exactly. One thread: the result is the same for any
// thread count, and a shared machine runs one thread fastest.
PipelineOptions ShortGa() {
  PipelineOptions options;
  options.ga.generations = 2000;
  options.ga.seed = 3;
  options.ga.threads = 1;
  return options;
}

// The Table 2 sweep, its default box and its exact optimum.
class Table2Pipeline : public ::testing::Test {
 protected:
  Table2Pipeline()
      : data_(testing::Table2Sweep()), scale_(ScaleOf(data_)),
        bounds_(DefaultBounds(FrictionModel(), scale_)), exact_(Identify("separable", {})) {}
  Fit Identify(const std::string& method, const PipelineOptions& options) const {
    return IdentificationPipeline(method, options).Identify(data_, FrictionModel(), scale_, bounds_);
  }
  Measurements data_;
  DataScale scale_;
  ParameterBounds bounds_;
  Fit exact_;
};

TEST_F(Table2Pipeline, GaPlusCeresReachesTheExactOptimumWithin1e9) {
  const Fit fit = Identify("ga+ceres", ShortGa());
  EXPECT_LT(RelativeDifference(fit.cost, exact_.cost), 1e-9);
  EXPECT_EQ(fit.method, "ga+ceres");
  ASSERT_EQ(fit.stages.size(), 2u);
  EXPECT_EQ(fit.stages[0].method, "ga");
  EXPECT_EQ(fit.stages[1].method, "ceres");
  // The refinement starts where the GA stopped.
  EXPECT_NEAR(fit.stages[1].initial_cost, fit.stages[0].final_cost, 1e-12);
  EXPECT_EQ(fit.evaluations, fit.stages[0].evaluations + fit.stages[1].evaluations);
  ASSERT_TRUE(fit.uncertainty.has_value());
  for (const auto& p : fit.uncertainty->parameters) EXPECT_TRUE(p.well_identified) << p.reason;
}

TEST_F(Table2Pipeline, GaPlusNloptRefinesFromTheGaResult) {
  const Fit fit = Identify("ga+nlopt:LN_BOBYQA", ShortGa());
  EXPECT_LT(RelativeDifference(fit.cost, exact_.cost), 1e-7);
  EXPECT_LE(fit.cost, fit.stages[0].final_cost);
}

TEST(IdentificationPipeline, RejectsMalformedMethodsWithTheReason) {
  const PipelineOptions options;
  auto message = [&options](const std::string& method) {
    try {
      IdentificationPipeline pipeline(method, options);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message("simplex").find("unknown method 'simplex'"), std::string::npos);
  EXPECT_NE(message("nlopt:LN_FOO").find("unknown NLopt algorithm 'LN_FOO'"), std::string::npos);
  // A slip is named with the name it may be; a prefix of many names is not a slip.
  EXPECT_NE(message("ga+seperable").find("unknown method 'seperable' (did you mean separable? "),
            std::string::npos);
  EXPECT_NE(message("nlopt:LN_BOBYQ").find("'LN_BOBYQ' (did you mean LN_BOBYQA? NLopt's names"),
            std::string::npos);
  EXPECT_NE(message("nlopt:LN_").find("'LN_' (NLopt's names"), std::string::npos);
  EXPECT_NE(message("ceres+ga").find("can only be the first stage"), std::string::npos);
  EXPECT_NE(message("ga+nlopt:GN_DIRECT_L").find("can only be the first stage"),
            std::string::npos);
  EXPECT_EQ(message("ga+nlopt:LN_BOBYQA"), "no exception");
  EXPECT_NE(message("ga+").find("empty stage"), std::string::npos);
  PipelineOptions robust;
  robust.ceres.loss = CeresIdentifier::Loss::kHuber;
  EXPECT_THROW(IdentificationPipeline("separable", robust), std::invalid_argument);
  EXPECT_NO_THROW(IdentificationPipeline("separable+ceres", robust));
}

TEST_F(Table2Pipeline, SeparableOnLugreIsRefusedWithTheMethodToUse) {
  Measurements log = data_;
  for (std::size_t i = 0; i < log.size(); ++i) log.signals["time"].push_back(0.01 * i);
  const FrictionModel lugre(ParseEffectList("lugre"));
  try {
    IdentificationPipeline("separable", {}).Identify(log, lugre, scale_,
                                                     DefaultBounds(lugre, scale_));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("use ga+ceres"), std::string::npos) << error.what();
  }
}

TEST_F(Table2Pipeline, AnEffectWhoseColumnIsMissingIsADataErrorNamingBoth) {
  const FrictionModel ripple(ParseEffectList("position-ripple"));
  try {
    IdentificationPipeline("separable", {}).Identify(data_, ripple, scale_,
                                                     DefaultBounds(ripple, scale_));
    FAIL() << "no exception";
  } catch (const DataError& error) {
    EXPECT_NE(std::string(error.what()).find("position-ripple needs the 'position' column"),
              std::string::npos)
        << error.what();
  }
}

// A column that looks like a slip for the one an effect needs is pointed out.
TEST(EffectColumns, AMisspeltColumnIsPointedOut) {
  Measurements data;
  data.source = "log.csv";
  data.speed = {-2.0, -1.0, 1.0, 2.0};
  data.torque = {-1.0, -0.5, 0.5, 1.0};
  data.signals["temprature"] = {25.0, 25.0, 25.0, 25.0};
  try {
    CheckModelInputs(data, FrictionModel(ParseEffectList("temperature")));
    FAIL() << "no exception";
  } catch (const DataError& error) {
    EXPECT_EQ(std::string(error.what()),
              "log.csv: effect temperature needs the 'temperature' column, which the data lack "
              "(columns: speed, torque, temprature; 'temprature' may be 'temperature' misspelt)");
  }
}

// A logger's missing-value code in the temperature column is refused, with its line,
// rather than fitted as a reading 1000 degrees below the others.
TEST_F(Table2Pipeline, ATemperatureAtOrBelowAbsoluteZeroIsADataErrorNamingItsLine) {
  const FrictionModel temperature(ParseEffectList("temperature"));
  Measurements data = data_;
  std::vector<double>& column = data.signals["temperature"];
  for (std::size_t i = 0; i < data.size(); ++i) column.push_back(20.0 + 0.1 * i);
  EXPECT_NO_THROW(CheckModelInputs(data, temperature));
  column[7] = -999.0;
  try {
    CheckModelInputs(data, temperature);
    FAIL() << "no exception";
  } catch (const DataError& error) {
    const std::string expected =
        ":" + std::to_string(data.line[7]) +
        ": temperature -999 degC is at or below absolute zero (-273.15 degC)";
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos) << error.what();
  }
  column[7] = -273.15;
  EXPECT_THROW(CheckModelInputs(data, temperature), DataError);
  // Without the temperature effect the column is not read.
  EXPECT_NO_THROW(CheckModelInputs(data, FrictionModel()));
}

}  // namespace
}  // namespace frictune
