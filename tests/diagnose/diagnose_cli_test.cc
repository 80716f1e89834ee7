// End-to-end tests of `frictune diagnose`: exit codes, messages and the JSON contract.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::Frictune;
using testing::TempPath;

TEST(DiagnoseCli, WritesTheContractKeysOnAMeasuredSweep) {
  const std::string json_path = TempPath("drive1.json");
  const auto run = Frictune("diagnose " + testing::SourcePath("data/measured/rvimlab_tro2021_drive1_steady_state.csv") +
                            " --quiet --json " + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("Where it fails"), std::string::npos);
  EXPECT_NE(run.output.find("Verdict:"), std::string::npos);
  std::ifstream file(json_path);
  const nlohmann::json json = nlohmann::json::parse(file);
  EXPECT_TRUE(json["base"]["rms"].is_number());
  ASSERT_TRUE(json["candidates"].is_array());
  ASSERT_FALSE(json["candidates"].empty());
  EXPECT_TRUE(json["candidates"][0]["effect"].is_string());
  EXPECT_TRUE(json["candidates"][0]["rms"].is_number());
  EXPECT_TRUE(json["missing_effect"].is_null() || json["missing_effect"].is_string());
  EXPECT_TRUE(json["remaining_structure"].is_boolean());
}

// With --auto the file still has the contract's keys, those of the first step, beside the
// loop's steps, and it renders as a report.
TEST(DiagnoseCli, AutoWritesTheContractKeysOfItsFirstStepAndTheSteps) {
  const std::string json_path = TempPath("drive1_auto.json");
  const auto run = Frictune("diagnose " + testing::SourcePath("data/measured/rvimlab_tro2021_drive1_steady_state.csv") +
                            " --auto --quiet --json " + json_path);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream file(json_path);
  const nlohmann::json json = nlohmann::json::parse(file);
  ASSERT_TRUE(json["steps"].is_array());
  ASSERT_FALSE(json["steps"].empty());
  const nlohmann::json& first = json["steps"][0];
  EXPECT_EQ(json["base"]["rms"], first["base"]["rms"]);
  ASSERT_EQ(json["candidates"].size(), first["candidates"].size());
  for (std::size_t i = 0; i < first["candidates"].size(); ++i) {
    EXPECT_EQ(json["candidates"][i]["effect"], first["candidates"][i]["effect"]);
    EXPECT_EQ(json["candidates"][i]["rms"], first["candidates"][i]["rms"]);
  }
  EXPECT_EQ(json["missing_effect"], first["missing_effect"]);
  EXPECT_LE(json["missing_effects"].size(), json["steps"].size());
  EXPECT_EQ(json["model"], json["steps"].back()["after"]["model"]);
  EXPECT_TRUE(json["remaining_structure"].is_boolean());
  const auto report = Frictune("report " + json_path + " -o " + TempPath("drive1_auto.html"));
  EXPECT_EQ(report.exit_code, 0) << report.output;
}

TEST(DiagnoseCli, BadDataNamesFileLineAndColumn) {
  const std::string path = TempPath("bad.csv");
  std::ofstream(path) << "speed,torque\n1,2\n2,abc\n";
  const auto run = Frictune("diagnose " + path + " --quiet");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find(path + ":3:"), std::string::npos) << run.output;
}

TEST(DiagnoseCli, TooLittleDataToCrossValidateSaysSo) {
  const std::string path = TempPath("short.csv");
  std::ofstream out(path);
  out << "speed,torque\n";
  for (int k = 1; k <= 6; ++k) out << 0.1 * k << "," << 1 + 0.1 * k << "\n" << -0.1 * k << "," << -1 - 0.1 * k << "\n";
  out.close();
  const auto run = Frictune("diagnose " + path + " --quiet");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("too little data to cross-validate"), std::string::npos) << run.output;
}

TEST(DiagnoseCli, ABadModelIsAUsageError) {
  const auto run = Frictune("diagnose " + testing::Table2SweepPath() + " --model +no-such-effect");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("no-such-effect"), std::string::npos) << run.output;
}

TEST(DiagnoseCli, ANegativeThreadCountIsAUsageErrorNamingOptionAndValue) {
  const auto run = Frictune("diagnose " + testing::Table2SweepPath() + " --quiet --threads -2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--threads"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("-2"), std::string::npos) << run.output;
}

TEST(DiagnoseCli, AModelEffectWhoseColumnIsMissingIsBadData) {
  const auto run = Frictune("diagnose " + testing::Table2SweepPath() + " --quiet --model +temperature");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("temperature"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace frictune
