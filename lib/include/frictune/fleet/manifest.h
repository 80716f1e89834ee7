#pragma once

#include <string>
#include <utility>
#include <vector>

namespace frictune {

// One joint of a fleet manifest.
struct ManifestEntry {
  std::string joint;           // the id; names the result file DIR/<joint>.json
  int line = 0;                // line of the manifest that defines it (1-based)
  std::string data;            // the `data` cell as written
  std::string data_path;       // the log, resolved against the manifest's folder
  std::string reference_path;  // a reference fit, resolved; empty when none is given
  // The other columns (robot, axis, date, ...), in the manifest's column order.
  std::vector<std::pair<std::string, std::string>> metadata;
  // Why the row cannot run (a duplicate id, a missing data cell, a wrong cell count);
  // empty for a row that can.
  std::string error;
};

// A fleet manifest: a CSV (the measurement CSV's comment and blank-line rules) with the
// columns `joint` and `data` and optionally `reference`; every other column is metadata.
// `data` and `reference` paths are relative to the manifest's folder unless absolute.
struct Manifest {
  std::string source;
  std::vector<std::string> metadata_columns;
  // One entry per joint id, in the order of first appearance. Rows that repeat an id
  // are folded into the first one, which then carries an error naming every line.
  std::vector<ManifestEntry> entries;
  // What may be a mistake but does not stop the run: a metadata column that looks like
  // `reference` misspelt when there is no `reference` column.
  std::vector<std::string> warnings;
};

// A joint id must be usable as a file name on every system: 1 to 128 characters from
// A-Z a-z 0-9 . _ - , not starting with '.'.
bool IsValidJointId(const std::string& joint);

// Throws DataError "SOURCE:LINE:COLUMN: ..." for what no record can be written for: no
// header, no `joint` or `data` column, a repeated column, a joint id that is not a valid
// file name. Problems of one joint's row are left in its entry's `error`.
Manifest ParseManifest(const std::string& text, const std::string& source,
                       const std::string& folder);
Manifest ReadManifest(const std::string& path);

}  // namespace frictune
