#pragma once

#include <string>

#include "frictune/fleet/manifest.h"

namespace frictune {

// The files a joint's result depends on, read once: its log and its reference fit, with
// the hashes a record's JointInput keeps of them. batch decides from these hashes whether
// a record is up to date, and merge whether a record still belongs to its manifest row.
struct JointFiles {
  std::string text;            // the log's contents; empty when it cannot be read
  std::string reference_text;  // the reference's contents; empty when none or unreadable
  // Why the log (or else the reference, "reference ...") cannot be read; empty when both can.
  std::string error;
  std::string data_hash;       // ContentHash of the log; empty when it cannot be read
  std::string reference_hash;  // ContentHash of the reference; empty when none or unreadable
};

// Reads `entry`'s log and reference. Never throws for a file that cannot be read: the
// reason goes to `error`. A bad manifest row (entry.error) is not read: every field is
// empty.
JointFiles ReadJointFiles(const ManifestEntry& entry);

}  // namespace frictune
