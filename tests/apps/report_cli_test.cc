// End-to-end tests of --report and frictune report: what the files carry, exit codes and
// messages. What the pages draw is tested in a browser (tests/report/report_browser_test.cc).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/run_frictune.h"
#include "scratch_files.h"
#include "test_support.h"

namespace frictune {
namespace {

using testing::ReadText;
using testing::TempPath;
using testing::CommandResult;
using testing::Frictune;

TEST(ReportCli, HelpTeachesWithExamplesAndListsTheKinds) {
  const CommandResult help = Frictune("report --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("Examples"), std::string::npos);
  EXPECT_NE(help.output.find("compare, diagnose, identify, simulate, tune"), std::string::npos)
      << help.output;
}

TEST(ReportCli, SavedResultRendersTheSamePageAsReport) {
  const std::string json = TempPath("fit.json"), direct = TempPath("direct.html"),
                    saved = TempPath("saved.html");
  const CommandResult run = Frictune("identify " + testing::Table2SweepPath() +
                                     " --method separable --quiet --json " + json +
                                     " --report " + direct);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json result = nlohmann::json::parse(ReadText(json));
  EXPECT_EQ(result["kind"], "identify");
  EXPECT_NE(result["run"]["command"].get<std::string>().find("--method separable"),
            std::string::npos);
  EXPECT_EQ(result["run"]["input"], testing::Table2SweepPath());
  EXPECT_EQ(result["measurements"]["speed"].size(), 100u);
  EXPECT_EQ(result["curves"]["residual"].size(), 100u);
  const CommandResult report = Frictune("report " + json + " -o " + saved);
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_EQ(ReadText(direct), ReadText(saved));
}

TEST(ReportCli, SimulateJsonCarriesEveryControlSample) {
  const std::string json = TempPath("sim.json");
  ASSERT_EQ(Frictune("simulate --duration 1 --json " + json).exit_code, 0);
  const nlohmann::json result = nlohmann::json::parse(ReadText(json));
  EXPECT_EQ(result["kind"], "simulate");
  EXPECT_EQ(result["trajectory"]["t"].size(), 1001u);  // 1 s at 1 kHz, both ends
  EXPECT_DOUBLE_EQ(result["trajectory"]["t"][1000].get<double>(), 1.0);
  EXPECT_EQ(result["trajectory"]["u_hat"].size(), 1001u);
}

// A plain tune --json, without --report, holds what its page draws: the starting gains,
// the search's history and each scenario's metrics and response before and after. A
// result without one of them is refused, naming the key and the command that writes it.
TEST(ReportCli, TuneJsonCarriesWhatItsPageDrawsAndAnIncompleteOneIsRefused) {
  const std::string json = TempPath("tune.json"), out = TempPath("tune.html"),
                    partial = TempPath("partial.json");
  const CommandResult tune = Frictune("tune --controller smc --duration 0.5 --budget 12 "
                                      "--population 6 --seed 4 --json " + json);
  ASSERT_EQ(tune.exit_code, 0) << tune.output;
  nlohmann::json result = nlohmann::json::parse(ReadText(json));
  EXPECT_EQ(result["gains_before"].size(), result["gains"].size());
  EXPECT_EQ(result["gains_before"]["lambda"], 5.0);  // the smc default, data/picking_manipulator.json
  EXPECT_FALSE(result["objective_history"].empty());
  ASSERT_EQ(result["scenarios"].size(), 9u);
  for (const char* side : {"before", "after"}) {
    const nlohmann::json& run = result["scenarios"][0][side];
    EXPECT_TRUE(run["metrics"].contains("iae")) << side;
    EXPECT_EQ(run["trajectory"]["t"].size(), 501u) << side;  // 0.5 s at 1 kHz, both ends
  }
  const CommandResult report = Frictune("report " + json + " -o " + out);
  EXPECT_EQ(report.exit_code, 0) << report.output;

  result.erase("gains_before");
  std::ofstream(partial) << result.dump();
  const CommandResult refused = Frictune("report " + partial + " -o " + TempPath("partial.html"));
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find(partial + ": a tune result without 'gains_before'"),
            std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("'frictune tune --json FILE' writes a complete one"),
            std::string::npos) << refused.output;
  result = nlohmann::json::parse(ReadText(json));
  result["scenarios"][3]["after"].erase("trajectory");
  std::ofstream(partial) << result.dump();
  const CommandResult nested = Frictune("report " + partial + " -o " + TempPath("partial.html"));
  EXPECT_EQ(nested.exit_code, 1);
  EXPECT_NE(nested.output.find("'scenarios[3].after.trajectory'"), std::string::npos)
      << nested.output;
  EXPECT_FALSE(std::filesystem::exists(TempPath("partial.html")));
}

TEST(ReportCli, BadInputsExitWithTheRightCodeAndSayWhy) {
  const std::string out = TempPath("bad.html"), no_kind = TempPath("nokind.json"),
                    broken = TempPath("broken.json");
  std::ofstream(no_kind) << "{\"params\": {}}\n";
  std::ofstream(broken) << "{\"kind\": \n";
  const CommandResult missing = Frictune("report /nonexistent.json -o " + out);
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  const CommandResult no_output = Frictune("report " + no_kind);
  EXPECT_EQ(no_output.exit_code, 2) << no_output.output;
  const CommandResult kindless = Frictune("report " + no_kind + " -o " + out);
  EXPECT_EQ(kindless.exit_code, 1);
  EXPECT_NE(kindless.output.find(no_kind), std::string::npos) << kindless.output;
  EXPECT_NE(kindless.output.find("\"kind\""), std::string::npos) << kindless.output;
  const CommandResult unparsable = Frictune("report " + broken + " -o " + out);
  EXPECT_EQ(unparsable.exit_code, 1);
  EXPECT_NE(unparsable.output.find("not valid JSON"), std::string::npos) << unparsable.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace frictune
