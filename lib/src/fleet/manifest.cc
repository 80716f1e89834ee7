#include "frictune/fleet/manifest.h"

#include <filesystem>
#include <map>

#include "frictune/data/csv_text.h"
#include "frictune/data/nearest_names.h"

namespace frictune {
namespace {

std::string Resolve(const std::string& folder, const std::string& path) {
  const std::filesystem::path given(path);
  if (given.is_absolute() || folder.empty()) return path;
  return (std::filesystem::path(folder) / given).string();
}

}  // namespace

bool IsValidJointId(const std::string& joint) {
  if (joint.empty() || joint.size() > 128 || joint[0] == '.') return false;
  for (const char c : joint) {
    const bool allowed = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                         (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    if (!allowed) return false;
  }
  return true;
}

Manifest ParseManifest(const std::string& text, const std::string& source,
                       const std::string& folder) {
  const std::vector<CsvLine> lines = SplitCsvText(text);
  if (lines.empty()) ThrowDataError(source, 0, 0, "no header line (expected joint,data,...)");
  const CsvLine& header = lines.front();
  int joint_column = -1;
  int data_column = -1;
  int reference_column = -1;
  Manifest manifest;
  manifest.source = source;
  for (std::size_t c = 0; c < header.cells.size(); ++c) {
    const std::string& name = header.cells[c];
    const int column = static_cast<int>(c);
    if (name.empty()) ThrowDataError(source, header.line, column + 1, "empty column name");
    for (std::size_t earlier = 0; earlier < c; ++earlier) {
      if (header.cells[earlier] == name) {
        ThrowDataError(source, header.line, column + 1, "duplicate column '" + name + "'");
      }
    }
    if (name == "joint") {
      joint_column = column;
    } else if (name == "data") {
      data_column = column;
    } else if (name == "reference") {
      reference_column = column;
    } else {
      manifest.metadata_columns.push_back(name);
    }
  }
  if (joint_column < 0 || data_column < 0) {
    const std::string missing = joint_column < 0 ? "joint" : "data";
    const std::string misspelt = MisspeltColumn({missing}, manifest.metadata_columns);
    ThrowDataError(source, header.line, 0,
                   "missing required column '" + missing +
                       "' (a manifest has joint,data and optionally reference and metadata" +
                       (misspelt.empty() ? "" : "; " + misspelt) + ")");
  }
  if (reference_column < 0) {
    const std::string misspelt = MisspeltColumn({"reference"}, manifest.metadata_columns);
    if (!misspelt.empty()) {
      manifest.warnings.push_back(source + ": no 'reference' column, so no joint is checked for "
                                  "drift; " + misspelt + " (it is read as metadata)");
    }
  }

  std::map<std::string, std::size_t> index_of;
  std::map<std::string, std::vector<int>> lines_of;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const CsvLine& row = lines[l];
    const std::string joint =
        joint_column < static_cast<int>(row.cells.size()) ? row.cells[joint_column] : "";
    if (!IsValidJointId(joint)) {
      ThrowDataError(source, row.line, joint_column + 1,
                     "joint id '" + joint +
                         "' is not a valid file name (1 to 128 of A-Z a-z 0-9 . _ -, not "
                         "starting with '.')");
    }
    lines_of[joint].push_back(row.line);
    if (index_of.count(joint)) continue;
    index_of[joint] = manifest.entries.size();

    ManifestEntry entry;
    entry.joint = joint;
    entry.line = row.line;
    if (row.cells.size() != header.cells.size()) {
      entry.error = source + ":" + std::to_string(row.line) + ": row has " +
                    std::to_string(row.cells.size()) + " cells, the header has " +
                    std::to_string(header.cells.size());
      manifest.entries.push_back(entry);
      continue;
    }
    for (std::size_t c = 0; c < row.cells.size(); ++c) {
      const int column = static_cast<int>(c);
      if (column == joint_column) continue;
      if (column == data_column) {
        entry.data = row.cells[c];
        entry.data_path = Resolve(folder, entry.data);
      } else if (column == reference_column) {
        if (!row.cells[c].empty()) entry.reference_path = Resolve(folder, row.cells[c]);
      } else {
        entry.metadata.emplace_back(header.cells[c], row.cells[c]);
      }
    }
    if (entry.data.empty()) {
      entry.error = source + ":" + std::to_string(row.line) + ":" +
                    std::to_string(data_column + 1) + ": empty 'data' cell";
    }
    manifest.entries.push_back(entry);
  }
  for (const auto& [joint, at] : lines_of) {
    if (at.size() < 2) continue;
    std::string list;
    for (std::size_t i = 0; i < at.size(); ++i) {
      list += (i == 0 ? "" : i + 1 == at.size() ? " and " : ", ") + std::to_string(at[i]);
    }
    manifest.entries[index_of[joint]].error =
        source + ": joint id '" + joint + "' is on lines " + list + "; each joint needs its own id";
  }
  return manifest;
}

Manifest ReadManifest(const std::string& path) {
  return ParseManifest(ReadTextFile(path), path,
                       std::filesystem::path(path).parent_path().string());
}

}  // namespace frictune
