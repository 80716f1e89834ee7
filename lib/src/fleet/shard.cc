#include "frictune/fleet/shard.h"

#include <stdexcept>

#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

long long SlurmNumber(const EnvironmentReader& getenv, const std::string& name) {
  const std::optional<std::string> text = getenv(name);
  if (!text) {
    throw std::invalid_argument(name +
                                " is not set: --shard auto runs inside a Slurm job array "
                                "(sbatch --array=0-N); elsewhere give --shard I/N");
  }
  const std::optional<std::uint64_t> value = ParseWholeNumber(*text, 0, 1000000000);
  if (!value) throw std::invalid_argument(name + " is '" + *text + "', not a task number");
  return static_cast<long long>(*value);
}

}  // namespace

std::string Shard::ToString() const { return std::to_string(index) + "/" + std::to_string(count); }

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  const std::string form = " (expected I/N with 0 <= I < N, e.g. 0/4)";
  if (slash == std::string::npos) throw std::invalid_argument("shard '" + text + "'" + form);
  const auto count = ParseWholeNumber(text.substr(slash + 1), 1, 1000000);
  const auto index = ParseWholeNumber(text.substr(0, slash), 0, 1000000);
  if (!count || !index || *index >= *count) {
    throw std::invalid_argument("shard '" + text + "'" + form);
  }
  return Shard{static_cast<int>(*index), static_cast<int>(*count)};
}

Shard ShardFromSlurm(const EnvironmentReader& getenv) {
  const long long id = SlurmNumber(getenv, "SLURM_ARRAY_TASK_ID");
  const long long minimum =
      getenv("SLURM_ARRAY_TASK_MIN") ? SlurmNumber(getenv, "SLURM_ARRAY_TASK_MIN") : 0;
  const bool has_count = static_cast<bool>(getenv("SLURM_ARRAY_TASK_COUNT"));
  const bool has_maximum = static_cast<bool>(getenv("SLURM_ARRAY_TASK_MAX"));
  if (!has_count && !has_maximum) {
    throw std::invalid_argument(
        "neither SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX is set, so the number of "
        "shards is unknown; give --shard I/N");
  }
  const long long count = has_count ? SlurmNumber(getenv, "SLURM_ARRAY_TASK_COUNT")
                                    : SlurmNumber(getenv, "SLURM_ARRAY_TASK_MAX") - minimum + 1;
  if (has_count && has_maximum &&
      SlurmNumber(getenv, "SLURM_ARRAY_TASK_MAX") - minimum + 1 != count) {
    throw std::invalid_argument(
        "the job array has " + std::to_string(count) + " tasks over IDs " +
        std::to_string(minimum) + "-" +
        std::to_string(SlurmNumber(getenv, "SLURM_ARRAY_TASK_MAX")) +
        ": --shard auto needs consecutive IDs (--array=MIN-MAX without a step or list)");
  }
  if (count < 1 || count > 1000000 || id < minimum || id - minimum >= count) {
    throw std::invalid_argument("SLURM_ARRAY_TASK_ID " + std::to_string(id) +
                                " is not one of the array's " + std::to_string(count) +
                                " consecutive IDs from " + std::to_string(minimum));
  }
  return Shard{static_cast<int>(id - minimum), static_cast<int>(count)};
}

std::optional<std::string> ProcessEnvironment(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (!value) return std::nullopt;
  return std::string(value);
}

}  // namespace frictune
