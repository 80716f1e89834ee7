#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace frictune {

// A deterministic share of a manifest: shard `index` of `count` (0 <= index < count)
// takes the entries k with k mod count == index, so shards are disjoint, cover the
// manifest together and differ in size by at most one entry.
struct Shard {
  int index = 0;
  int count = 1;

  bool Contains(std::size_t entry) const {
    return static_cast<int>(entry % static_cast<std::size_t>(count)) == index;
  }
  std::string ToString() const;  // "I/N"
};

// Parses "I/N" (0-based I). Throws std::invalid_argument naming the text.
Shard ParseShard(const std::string& text);

// The shard of a task of a Slurm job array, from SLURM_ARRAY_TASK_ID with
// SLURM_ARRAY_TASK_MIN and either SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MAX:
// index = ID - MIN, count = COUNT (or MAX - MIN + 1). `getenv` reads a variable, returning
// nullopt when it is unset. Throws std::invalid_argument saying which variable is missing
// or bad, and for an array with a step (COUNT != MAX - MIN + 1), whose IDs do not map
// onto consecutive shards.
using EnvironmentReader = std::function<std::optional<std::string>(const std::string&)>;
Shard ShardFromSlurm(const EnvironmentReader& getenv);

// The process environment, for ShardFromSlurm.
std::optional<std::string> ProcessEnvironment(const std::string& name);

}  // namespace frictune
