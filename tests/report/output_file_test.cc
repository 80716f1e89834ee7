#include "frictune/report/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scratch_files.h"

namespace frictune {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(WriteFileAtomically, ReplacesTheFileAndLeavesNoTemporary) {
  const testing::ScratchFolder scratch("output_file_test");
  const std::filesystem::path folder = scratch.Path();
  const auto path = folder / "out.json";
  WriteFileAtomically(path.string(), "first");
  WriteFileAtomically(path.string(), "second");
  EXPECT_EQ(Slurp(path), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(WriteFileAtomically, FailsWithThePathForAMissingFolder) {
  try {
    WriteFileAtomically("/nonexistent/folder/out.json", "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/folder/out.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace frictune
