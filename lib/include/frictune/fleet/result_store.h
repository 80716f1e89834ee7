#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "frictune/fleet/manifest.h"

namespace frictune {

// What a joint's result depends on. A result whose input equals the current one is up
// to date and is not computed again.
struct JointInput {
  std::string command;         // "identify" or "diagnose"
  std::string options;         // the command's options, canonical text
  std::string data_hash;       // ContentHash of the log; empty when it cannot be read
  std::string reference_hash;  // ContentHash of the reference; empty when none

  nlohmann::json ToJson() const;
  // The inverse of ToJson; a key that is missing or not a string reads as empty.
  static JointInput FromJson(const nlohmann::json& json);
  bool operator==(const JointInput& other) const;
};

// The folder of one fleet's results: one record per joint, DIR/<joint>.json, written
// whole or not at all. A record holds
//   kind "frictune-fleet-record", joint, line (of the manifest), data (as in the
//   manifest), metadata (column -> text), command, input (JointInput), result (the
//   command's JSON, or null), error (null or the reason), reference (null, or the
//   reference's `source` and its estimates as EstimatesToJson writes them).
class ResultStore {
 public:
  // Creates the folder if needed; throws std::runtime_error naming it when it cannot.
  explicit ResultStore(std::string folder);

  const std::string& folder() const { return folder_; }
  std::string PathOf(const std::string& joint) const;

  // True when DIR/<joint>.json is a record of this joint for `input` (a record that does
  // not parse, or a path that is not a file, is not current: it is computed again).
  bool IsCurrent(const std::string& joint, const JointInput& input) const;

  // Writes the record of `entry`: `result` or else `error`, and the reference.
  void Write(const ManifestEntry& entry, const JointInput& input, const nlohmann::json& result,
             const std::string& error, const nlohmann::json& reference) const;

 private:
  std::string folder_;
};

// The kind tag of a record, so that merge tells records from other JSON files.
extern const char* const kFleetRecordKind;

}  // namespace frictune
