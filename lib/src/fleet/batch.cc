#include "frictune/fleet/batch.h"

#include <exception>
#include <mutex>
#include <stdexcept>

#include "frictune/fleet/drift.h"
#include "frictune/fleet/joint_files.h"
#include "frictune/validation.h"
#include "../optimize/worker_team.h"

namespace frictune {
namespace {

enum class Outcome { kComputed, kSkipped, kFailed };

Outcome RunJoint(const ManifestEntry& entry, const JointAnalysis& analysis,
                 const ResultStore& store, const BatchOptions& options) {
  const JointFiles files = ReadJointFiles(entry);
  const JointInput input{options.command, options.options, files.data_hash, files.reference_hash};
  if (!entry.error.empty()) {
    // A bad manifest row costs nothing to record again, and its record must follow the
    // manifest as soon as the row is mended.
    store.Write(entry, input, nullptr, entry.error, nullptr);
    return Outcome::kFailed;
  }
  if (store.IsCurrent(entry.joint, input)) return Outcome::kSkipped;

  std::string error = files.error;
  nlohmann::json reference = nullptr;
  if (error.empty() && !entry.reference_path.empty()) {
    try {
      const nlohmann::json parsed = nlohmann::json::parse(files.reference_text);
      reference = EstimatesToJson(EstimatesFromFitJson(parsed, entry.reference_path));
      reference["source"] = entry.reference_path;
    } catch (const nlohmann::json::parse_error& failure) {
      error = "reference " + entry.reference_path + ": not valid JSON (" + failure.what() + ")";
    } catch (const std::exception& failure) {
      error = std::string("reference ") + failure.what();
    }
  }
  nlohmann::json result = nullptr;
  if (error.empty()) {
    try {
      result = analysis(files.text, entry.data_path);
    } catch (const std::exception& failure) {
      error = failure.what();
    }
  }
  store.Write(entry, input, result, error, reference);
  return error.empty() ? Outcome::kComputed : Outcome::kFailed;
}

}  // namespace

void BatchOptions::Validate() const {
  RequireAtLeast("jobs", jobs, 0);
  if (command.empty()) throw std::invalid_argument("batch command is empty");
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard " + shard.ToString() + " is not I/N with 0 <= I < N");
  }
}

BatchProgress RunBatch(const Manifest& manifest, const JointAnalysis& analysis,
                       const ResultStore& store, const BatchOptions& options) {
  options.Validate();
  std::vector<const ManifestEntry*> selected;
  for (std::size_t k = 0; k < manifest.entries.size(); ++k) {
    if (options.shard.Contains(k)) selected.push_back(&manifest.entries[k]);
  }
  BatchProgress progress;
  progress.total = selected.size();
  const int threads = internal::ThreadCount(options.jobs);
  std::mutex mutex;  // guards progress and the progress callback
  // Joints take very different times (a bad row is instant, a GA run is not), so each
  // thread takes the next joint when it is free; idle threads sleep. Only a record that
  // cannot be written throws: the batch goes on, and the first such failure by the
  // manifest's order is rethrown once it is done.
  internal::RunEach(threads, static_cast<int>(selected.size()), [&](int k) {
    const Outcome outcome = RunJoint(*selected[k], analysis, store, options);
    const std::lock_guard<std::mutex> lock(mutex);
    ++progress.finished;
    if (outcome == Outcome::kSkipped) {
      ++progress.skipped;
    } else {
      ++progress.computed;
      if (outcome == Outcome::kFailed) ++progress.failed;
    }
    if (options.progress) options.progress(progress);
  });
  return progress;
}

}  // namespace frictune
