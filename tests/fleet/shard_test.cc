#include "frictune/fleet/shard.h"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

namespace frictune {
namespace {

TEST(ParseShard, ReadsIndexAndCount) {
  const Shard shard = ParseShard("2/8");
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 8);
  EXPECT_EQ(shard.ToString(), "2/8");
}

TEST(ParseShard, RejectsIndexOutsideTheCountAndMalformedText) {
  for (const char* text : {"4/4", "1/0", "-1/4", "1", "a/4", "1/4x", "/4", "1/"}) {
    EXPECT_THROW(ParseShard(text), std::invalid_argument) << text;
  }
}

TEST(Shard, SharesPartitionTheEntriesIntoNearlyEqualParts) {
  const int count = 7;
  const std::size_t entries = 200;
  std::vector<int> owners(entries, 0);
  std::vector<std::size_t> sizes(count, 0);
  for (int i = 0; i < count; ++i) {
    for (std::size_t k = 0; k < entries; ++k) {
      if (Shard{i, count}.Contains(k)) {
        ++owners[k];
        ++sizes[i];
      }
    }
  }
  for (std::size_t k = 0; k < entries; ++k) EXPECT_EQ(owners[k], 1) << k;
  // 200 = 7 * 28 + 4: four shards of 29 and three of 28.
  for (int i = 0; i < count; ++i) EXPECT_EQ(sizes[i], i < 4 ? 29u : 28u) << i;
}

EnvironmentReader Environment(std::map<std::string, std::string> variables) {
  return [variables](const std::string& name) -> std::optional<std::string> {
    const auto found = variables.find(name);
    if (found == variables.end()) return std::nullopt;
    return found->second;
  };
}

TEST(ShardFromSlurm, MapsArrayTaskIdsOntoShardsFromTheirMinimum) {
  const Shard from_max = ShardFromSlurm(Environment({{"SLURM_ARRAY_TASK_ID", "5"},
                                                     {"SLURM_ARRAY_TASK_MIN", "4"},
                                                     {"SLURM_ARRAY_TASK_MAX", "7"}}));
  EXPECT_EQ(from_max.index, 1);
  EXPECT_EQ(from_max.count, 4);
  const Shard from_count =
      ShardFromSlurm(Environment({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "3"}}));
  EXPECT_EQ(from_count.index, 0);
  EXPECT_EQ(from_count.count, 3);
}

std::string SlurmError(std::map<std::string, std::string> variables) {
  try {
    ShardFromSlurm(Environment(variables));
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "no error";
}

TEST(ShardFromSlurm, SaysWhichVariableIsMissingOrWrong) {
  EXPECT_NE(SlurmError({}).find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos);
  EXPECT_NE(SlurmError({{"SLURM_ARRAY_TASK_ID", "1"}}).find("SLURM_ARRAY_TASK_COUNT"),
            std::string::npos);
  EXPECT_NE(SlurmError({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "2"}})
                .find("SLURM_ARRAY_TASK_ID is 'x'"),
            std::string::npos);
  // --array=0-6:2 has IDs 0, 2, 4, 6: four tasks over seven IDs.
  EXPECT_NE(SlurmError({{"SLURM_ARRAY_TASK_ID", "2"},
                        {"SLURM_ARRAY_TASK_MIN", "0"},
                        {"SLURM_ARRAY_TASK_MAX", "6"},
                        {"SLURM_ARRAY_TASK_COUNT", "4"}})
                .find("needs consecutive IDs"),
            std::string::npos);
  EXPECT_NE(SlurmError({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})
                .find("not one of the array's 4"),
            std::string::npos);
}

}  // namespace
}  // namespace frictune
