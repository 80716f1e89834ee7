#include "frictune/fleet/manifest.h"

#include <gtest/gtest.h>

#include "frictune/data/csv_reader.h"

namespace frictune {
namespace {

TEST(ParseManifest, ResolvesPathsAgainstTheFolderAndKeepsMetadataInColumnOrder) {
  const Manifest manifest = ParseManifest(
      "# fleet of line 3\n"
      "robot,joint,data,reference,axis\n"
      "\n"
      "r1,r1-a1,logs/a1.csv,refs/a1.json,1\n"
      "r1,r1-a2,/abs/a2.csv,,2\n",
      "fleet.csv", "/site");
  ASSERT_EQ(manifest.entries.size(), 2u);
  EXPECT_EQ(manifest.metadata_columns, (std::vector<std::string>{"robot", "axis"}));
  const ManifestEntry& first = manifest.entries[0];
  EXPECT_EQ(first.joint, "r1-a1");
  EXPECT_EQ(first.line, 4);
  EXPECT_EQ(first.data, "logs/a1.csv");
  EXPECT_EQ(first.data_path, "/site/logs/a1.csv");
  EXPECT_EQ(first.reference_path, "/site/refs/a1.json");
  EXPECT_EQ(first.metadata,
            (std::vector<std::pair<std::string, std::string>>{{"robot", "r1"}, {"axis", "1"}}));
  EXPECT_TRUE(first.error.empty());
  EXPECT_EQ(manifest.entries[1].data_path, "/abs/a2.csv");
  EXPECT_TRUE(manifest.entries[1].reference_path.empty());
}

TEST(ParseManifest, FoldsARepeatedIdIntoOneEntryWhoseErrorNamesEveryLine) {
  const Manifest manifest =
      ParseManifest("joint,data\nA,a.csv\nB,b.csv\nA,c.csv\nA,d.csv\n", "m.csv", "");
  ASSERT_EQ(manifest.entries.size(), 2u);
  EXPECT_EQ(manifest.entries[0].joint, "A");
  EXPECT_EQ(manifest.entries[0].error,
            "m.csv: joint id 'A' is on lines 2, 4 and 5; each joint needs its own id");
  EXPECT_TRUE(manifest.entries[1].error.empty());
}

TEST(ParseManifest, GivesARowWithTheWrongCellCountOrNoDataAnErrorOfItsOwn) {
  const Manifest manifest =
      ParseManifest("joint,data,robot\nA,a.csv\nB,,r2\nC,c.csv,r3\n", "m.csv", "");
  ASSERT_EQ(manifest.entries.size(), 3u);
  EXPECT_EQ(manifest.entries[0].error, "m.csv:2: row has 2 cells, the header has 3");
  EXPECT_EQ(manifest.entries[1].error, "m.csv:3:2: empty 'data' cell");
  EXPECT_TRUE(manifest.entries[2].error.empty());
}

TEST(ParseManifest, RejectsWhatNoRecordCanBeWrittenFor) {
  const auto message = [](const std::string& text) {
    try {
      ParseManifest(text, "m.csv", "");
    } catch (const DataError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("joint,log\nA,a.csv\n"),
            "m.csv:1: missing required column 'data' (a manifest has joint,data and "
            "optionally reference and metadata)");
  EXPECT_EQ(message("joint,dta\nA,a.csv\n"),
            "m.csv:1: missing required column 'data' (a manifest has joint,data and "
            "optionally reference and metadata; 'dta' may be 'data' misspelt)");
  EXPECT_EQ(message("joint,data,data\n"), "m.csv:1:3: duplicate column 'data'");
  EXPECT_EQ(message("# only a comment\n"), "m.csv: no header line (expected joint,data,...)");
  EXPECT_NE(message("data,joint\na.csv,../etc/x\n").find("m.csv:2:2: joint id '../etc/x'"),
            std::string::npos);
  EXPECT_NE(message("joint,data\n,a.csv\n").find("m.csv:2:1: joint id ''"), std::string::npos);
}

// A column that may be `reference` misspelt is warned about, since every joint would run
// without a drift check; a date column beside `data`, one edit from it, is not.
TEST(ParseManifest, WarnsOfAColumnThatMayBeReferenceMisspelt) {
  const Manifest misspelt = ParseManifest("joint,data,refrence\nA,a.csv,a.json\n", "m.csv", "");
  EXPECT_EQ(misspelt.warnings,
            (std::vector<std::string>{"m.csv: no 'reference' column, so no joint is checked for "
                                      "drift; 'refrence' may be 'reference' misspelt (it is read "
                                      "as metadata)"}));
  EXPECT_TRUE(misspelt.entries[0].reference_path.empty());
  EXPECT_TRUE(ParseManifest("joint,data,date\nA,a.csv,2026-06\n", "m.csv", "").warnings.empty());
  EXPECT_TRUE(
      ParseManifest("joint,data,reference,referee\nA,a.csv,a.json,x\n", "m.csv", "").warnings.empty());
}

TEST(IsValidJointId, AcceptsPortableFileNamesOnly) {
  EXPECT_TRUE(IsValidJointId("robot-07.axis_3"));
  EXPECT_FALSE(IsValidJointId(""));
  EXPECT_FALSE(IsValidJointId(".hidden"));
  EXPECT_FALSE(IsValidJointId("a/b"));
  EXPECT_FALSE(IsValidJointId("a b"));
  EXPECT_FALSE(IsValidJointId(std::string(129, 'x')));
  EXPECT_TRUE(IsValidJointId(std::string(128, 'x')));
}

}  // namespace
}  // namespace frictune
