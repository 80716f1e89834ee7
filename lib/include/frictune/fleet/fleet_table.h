#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "frictune/fleet/drift.h"
#include "frictune/fleet/manifest.h"
#include "frictune/fleet/result_store.h"

namespace frictune {

// One joint of a merged fleet.
struct FleetRow {
  std::string joint;
  std::string command;
  std::vector<std::pair<std::string, std::string>> metadata;
  std::optional<double> rms;                                   // [N*m]; none for an error record
  std::vector<std::pair<std::string, nlohmann::json>> params;  // name -> value or null
  std::optional<std::string> error;
  // Diagnose results only: the effect the diagnosis found missing, "" when none.
  std::optional<std::string> missing_effect;
  std::map<std::string, ParameterDrift> drift;  // empty without a reference
  bool flagged = false;                         // some parameter's drift is flagged
  // The record's `data` cell and input (the hashes of the log and reference it was
  // computed from), which MatchManifest compares with the manifest row.
  std::string data;
  JointInput input;
  // MatchManifest: the record is not of the manifest row's current files; the row then
  // has no values, and `error` says what changed.
  bool stale = false;
};

// Reads every record of a result folder (files DIR/*.json of kind kFleetRecordKind) and
// computes each joint's drift against its reference. Rows come flagged joints first,
// then failed joints, then the rest, each group by joint id: the order depends only on
// the records, never on how the batch was sharded. Throws std::invalid_argument naming a
// file that is not valid JSON, and a JSON file that is not a record.
std::vector<FleetRow> ReadFleet(const std::string& folder, const DriftOptions& drift);

// The rows of `manifest`'s joints only, one per joint, in ReadFleet's order: a joint
// without a record gets a failed row saying that it has no result yet (its shard has not
// run, or stopped before it), and records of joints not in the manifest are left out. A
// record whose log or reference hash differs from that of the row's files now (the row
// names another log, or the log or reference changed since; batch would compute it
// again) gets a failed row marked stale that says so. Reads every matched row's files.
std::vector<FleetRow> MatchManifest(const std::vector<FleetRow>& rows, const Manifest& manifest);

// The merge JSON of the contract: {"joints": [...], "summary": {...}, "drift_options"}.
// Each joint has joint, rms, params, error, flagged, stale, drift (name -> change, relative,
// z, flagged, reference, value), metadata, command, and missing_effect where diagnosed.
nlohmann::json FleetToJson(const std::vector<FleetRow>& rows, const DriftOptions& drift);

// One CSV line per joint in the same order: joint, flagged, error, rms, missing_effect,
// the metadata columns, each parameter, then per parameter with drift its change and z,
// and `moved` (the flagged parameters and their relative change).
std::string FormatFleetCsv(const std::vector<FleetRow>& rows);

// The terminal summary: counts (and, for diagnosed joints, how many lack each effect,
// "none" for those that lack none), then each flagged joint with the parameters that moved,
// by how much and how significantly (and its missing effect where diagnosed), then each
// failed joint with its reason (up to `max_listed` of each, 0 = all).
std::string FormatFleetSummary(const std::vector<FleetRow>& rows, std::size_t max_listed);

}  // namespace frictune
