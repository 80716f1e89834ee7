#include "frictune/fleet/fleet_table.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "scratch_files.h"
#include "frictune/fleet/result_store.h"

namespace frictune {
namespace {

using testing::ScratchFolder;
using testing::WriteText;

nlohmann::json FitWith(double fc, double fc_se, double rms) {
  return {{"params", {{"Fc_pos", fc}, {"vs_pos", nullptr}}},
          {"rms", rms},
          {"uncertainty", {{"parameters", {{"Fc_pos", {{"standard_error", fc_se}}}}}}}};
}

void Write(const ResultStore& store, const std::string& joint, const nlohmann::json& result,
           const std::string& error, const nlohmann::json& reference) {
  ManifestEntry entry;
  entry.joint = joint;
  entry.data = joint + ".csv";
  entry.metadata = {{"robot", joint.substr(0, 1)}};
  store.Write(entry, JointInput{"identify", "", "", ""}, result, error, reference);
}

class FleetTableTest : public ::testing::Test {
 protected:
  FleetTableTest() : folder_("fleet_table_test"), store_(folder_.Path()) {
    const nlohmann::json reference = FitWith(1.0, 0.01, 0.02);
    Write(store_, "c-steady", FitWith(1.01, 0.01, 0.02), "", reference);
    Write(store_, "b-worn", FitWith(1.25, 0.01, 0.03), "", reference);
    Write(store_, "a-broken", nullptr, "a.csv:3:2: 'x' is not a number, sadly", nullptr);
    Write(store_, "d-new", FitWith(2.0, 0.01, 0.02), "", nullptr);
    Write(store_, "a-worn", FitWith(0.5, 0.01, 0.02), "", reference);
  }
  ScratchFolder folder_;
  ResultStore store_;
};

TEST_F(FleetTableTest, PutsFlaggedJointsFirstThenFailedOnesThenTheRestEachById) {
  const auto rows = ReadFleet(folder_.Path(), DriftOptions{});
  std::vector<std::string> order;
  for (const auto& row : rows) order.push_back(row.joint);
  EXPECT_EQ(order, (std::vector<std::string>{"a-worn", "b-worn", "a-broken", "c-steady", "d-new"}));
  EXPECT_TRUE(rows[1].flagged);
  EXPECT_NEAR(rows[1].drift.at("Fc_pos").z, 0.25 / std::sqrt(2e-4), 1e-9);
  EXPECT_FALSE(rows[3].flagged);  // 1 % up at z 0.7: neither significant nor large
  EXPECT_TRUE(rows[4].drift.empty());
  EXPECT_EQ(rows[2].error.value(), "a.csv:3:2: 'x' is not a number, sadly");
  EXPECT_FALSE(rows[2].rms.has_value());
}

TEST_F(FleetTableTest, JsonCarriesTheContractKeysPerJoint) {
  const DriftOptions drift;
  const nlohmann::json json = FleetToJson(ReadFleet(folder_.Path(), drift), drift);
  ASSERT_EQ(json["joints"].size(), 5u);
  const nlohmann::json& worn = json["joints"][1];
  EXPECT_EQ(worn["joint"], "b-worn");
  EXPECT_EQ(worn["rms"], 0.03);
  EXPECT_EQ(worn["params"]["Fc_pos"], 1.25);
  EXPECT_TRUE(worn["params"]["vs_pos"].is_null());
  EXPECT_TRUE(worn["error"].is_null());
  EXPECT_EQ(worn["flagged"], true);
  EXPECT_NEAR(worn["drift"]["Fc_pos"]["change"].get<double>(), 0.25, 1e-12);
  EXPECT_EQ(worn["drift"]["Fc_pos"]["flagged"], true);
  EXPECT_EQ(worn["drift"].count("vs_pos"), 0u);
  EXPECT_EQ(worn["metadata"]["robot"], "b");
  EXPECT_EQ(json["summary"]["flagged"], 2);
  EXPECT_EQ(json["summary"]["failed"], 1);
  EXPECT_EQ(json["joints"][2]["error"], "a.csv:3:2: 'x' is not a number, sadly");
}

TEST_F(FleetTableTest, CsvQuotesCellsWithCommasAndListsWhatMoved) {
  const std::string csv = FormatFleetCsv(ReadFleet(folder_.Path(), DriftOptions{}));
  std::istringstream lines(csv);
  std::string header, first, second, third;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  std::getline(lines, third);
  EXPECT_EQ(header,
            "joint,flagged,error,rms,robot,Fc_pos,vs_pos,drift_Fc_pos_change,drift_Fc_pos_z,moved");
  EXPECT_EQ(first.substr(0, 17), "a-worn,true,,0.02");
  EXPECT_NE(first.find(",Fc_pos -50.0%"), std::string::npos);
  EXPECT_NE(second.find(",Fc_pos +25.0%"), std::string::npos);
  EXPECT_EQ(third, "a-broken,false,\"a.csv:3:2: 'x' is not a number, sadly\",,a,,,,,");
}

TEST_F(FleetTableTest, SummaryNamesTheParametersThatMovedAndTheFailures) {
  const std::string summary = FormatFleetSummary(ReadFleet(folder_.Path(), DriftOptions{}), 0);
  EXPECT_NE(summary.find("5 joints: 4 analysed, 1 failed; 2 of 3 with a reference flagged"),
            std::string::npos);
  EXPECT_NE(summary.find("b-worn  Fc_pos +0.25 (+25.0%, z 17.7)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("a-broken: a.csv:3:2"), std::string::npos);
  const std::string short_list = FormatFleetSummary(ReadFleet(folder_.Path(), DriftOptions{}), 1);
  EXPECT_NE(short_list.find("... and 1 more"), std::string::npos);
}

TEST_F(FleetTableTest, RejectsAJsonFileThatIsNotARecord) {
  WriteText(folder_.Path("notes.json"), R"({"hello": 1})");
  EXPECT_THROW(ReadFleet(folder_.Path(), DriftOptions{}), std::invalid_argument);
  WriteText(folder_.Path("notes.json"), "{");
  EXPECT_THROW(ReadFleet(folder_.Path(), DriftOptions{}), std::invalid_argument);
}

TEST_F(FleetTableTest, AManifestKeepsItsJointsAndNamesTheOnesWithoutAResult) {
  const Manifest manifest = ParseManifest(
      "joint,data,robot\nb-worn,b.csv,b\nc-steady,c.csv,c\ne-late,e.csv,e\n", "m.csv", "");
  const auto rows = MatchManifest(ReadFleet(folder_.Path(), DriftOptions{}), manifest);
  std::vector<std::string> order;
  for (const auto& row : rows) order.push_back(row.joint);
  EXPECT_EQ(order, (std::vector<std::string>{"b-worn", "e-late", "c-steady"}));
  EXPECT_TRUE(rows[0].flagged);
  EXPECT_EQ(rows[1].error.value(),
            "m.csv:4: no result yet (its shard has not run, or stopped before this joint)");
  EXPECT_EQ(rows[1].metadata, (std::vector<std::pair<std::string, std::string>>{{"robot", "e"}}));
}

TEST(ReadFleet, IgnoresTheTemporaryFileOfAKilledWrite) {
  ScratchFolder folder("fleet_table_tmp");
  WriteText(folder.Path("j.json.tmp.123"), "{\"kind\": \"frictune-fl");
  EXPECT_TRUE(ReadFleet(folder.Path(), DriftOptions{}).empty());
}

}  // namespace
}  // namespace frictune
