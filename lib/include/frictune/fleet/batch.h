#pragma once

#include <cstddef>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "frictune/fleet/manifest.h"
#include "frictune/fleet/result_store.h"
#include "frictune/fleet/shard.h"

namespace frictune {

// One joint's analysis: from the text of its log and the log's path (for messages) to
// the command's JSON (identify: the fit JSON). Throws for a joint that fails; the
// message becomes the joint's error. Called from several threads at once.
using JointAnalysis =
    std::function<nlohmann::json(const std::string& text, const std::string& source)>;

// How far a batch has got, over the joints of its shard.
struct BatchProgress {
  std::size_t total = 0;     // joints in the shard
  std::size_t finished = 0;  // computed + skipped
  std::size_t computed = 0;  // analysed and written now (failures included)
  std::size_t skipped = 0;   // up to date from an earlier run
  std::size_t failed = 0;    // written now as an error record
};

struct BatchOptions {
  std::string command = "identify";  // recorded in each JointInput
  std::string options;               // the command's options as canonical text, recorded likewise
  Shard shard;
  int jobs = 0;  // joints analysed at once; 0 = every core
  // Called after each joint, from one thread at a time; may be empty.
  std::function<void(const BatchProgress&)> progress;

  // Throws std::invalid_argument naming a negative `jobs`, an empty `command` or a shard
  // outside 0 <= index < count.
  void Validate() const;
};

// Runs `analysis` on every joint of the manifest in `options.shard` whose record in
// `store` is not current, in parallel, and writes each record atomically as soon as it
// is done, so that a killed run loses only the joints in flight. A joint that fails (bad
// manifest row, unreadable log or reference, an analysis that throws) gets an error
// record and the batch goes on. Throws only when a record cannot be written.
BatchProgress RunBatch(const Manifest& manifest, const JointAnalysis& analysis,
                       const ResultStore& store, const BatchOptions& options);

}  // namespace frictune
