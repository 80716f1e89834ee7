#include "frictune/fleet/joint_files.h"

#include <exception>

#include "frictune/data/csv_text.h"
#include "frictune/fleet/content_hash.h"

namespace frictune {
namespace {

// A file's text, or the reason it cannot be read in `*error` (left as it is on success).
std::string ReadOrExplain(const std::string& path, std::string* error) {
  try {
    return ReadTextFile(path);
  } catch (const std::exception& failure) {
    if (error->empty()) *error = failure.what();
    return "";
  }
}

}  // namespace

JointFiles ReadJointFiles(const ManifestEntry& entry) {
  JointFiles files;
  if (!entry.error.empty()) return files;
  files.text = ReadOrExplain(entry.data_path, &files.error);
  if (files.error.empty()) files.data_hash = ContentHash(files.text);
  if (!entry.reference_path.empty()) {
    std::string reference_error;
    files.reference_text = ReadOrExplain(entry.reference_path, &reference_error);
    if (reference_error.empty()) {
      files.reference_hash = ContentHash(files.reference_text);
    } else if (files.error.empty()) {
      files.error = "reference " + reference_error;
    }
  }
  return files;
}

}  // namespace frictune
