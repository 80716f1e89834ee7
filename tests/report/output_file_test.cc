#include "frictune/report/output_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

namespace frictune {
namespace {

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(WriteFileAtomically, ReplacesTheFileAndLeavesNoTemporary) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("frictune_output_file_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto path = folder / "out.json";
  WriteFileAtomically(path.string(), "first");
  WriteFileAtomically(path.string(), "second");
  EXPECT_EQ(Slurp(path), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(folder);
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
