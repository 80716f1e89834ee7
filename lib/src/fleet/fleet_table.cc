#include "frictune/fleet/fleet_table.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "frictune/data/parse_number.h"
#include "frictune/fleet/joint_files.h"
#include "frictune/fleet/result_store.h"

namespace frictune {
namespace {

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// The fit inside a command's result: identify's result is the fit; a result with a
// `base` fit (diagnose) is read through it.
const nlohmann::json* FitOf(const nlohmann::json& result) {
  if (result.is_object() && result.contains("params")) return &result;
  if (result.is_object() && result.contains("base") && result.at("base").is_object() &&
      result.at("base").contains("params")) {
    return &result.at("base");
  }
  return nullptr;
}

FleetRow RowFromRecord(const nlohmann::json& record, const std::string& path,
                       const DriftOptions& drift) {
  FleetRow row;
  row.joint = record.value("joint", "");
  row.command = record.value("command", "");
  row.data = record.value("data", "");
  row.input = JointInput::FromJson(record.value("input", nlohmann::json()));
  if (record.contains("metadata") && record.at("metadata").is_object()) {
    for (const auto& [column, value] : record.at("metadata").items()) {
      row.metadata.emplace_back(column,
                                value.is_string() ? value.get<std::string>() : value.dump());
    }
  }
  if (record.contains("error") && record.at("error").is_string()) {
    row.error = record.at("error").get<std::string>();
    return row;
  }
  const nlohmann::json& result = record.contains("result") ? record.at("result") : nlohmann::json();
  if (result.is_object() && result.contains("missing_effect")) {
    const nlohmann::json& effect = result.at("missing_effect");
    row.missing_effect = effect.is_string() ? effect.get<std::string>() : "";
  }
  const nlohmann::json* fit = FitOf(result);
  if (!fit) {
    row.error = path + ": the record has neither an error nor a result with 'params'";
    return row;
  }
  if (fit->contains("rms") && fit->at("rms").is_number()) row.rms = fit->at("rms").get<double>();
  for (const auto& [name, value] : fit->at("params").items()) row.params.emplace_back(name, value);
  if (record.contains("reference") && record.at("reference").is_object()) {
    row.drift = ComputeDrift(EstimatesFromFitJson(*fit, path),
                             EstimatesFromFitJson(record.at("reference"), path), drift);
    row.flagged = std::any_of(row.drift.begin(), row.drift.end(),
                              [](const auto& entry) { return entry.second.flagged; });
  }
  return row;
}

struct Counts {
  std::size_t failed = 0, stale = 0, flagged = 0, with_reference = 0;
};

Counts Count(const std::vector<FleetRow>& rows) {
  Counts counts;
  for (const auto& row : rows) {
    counts.failed += row.error ? 1 : 0;
    counts.stale += row.stale ? 1 : 0;
    counts.flagged += row.flagged ? 1 : 0;
    counts.with_reference += row.drift.empty() ? 0 : 1;
  }
  return counts;
}

int Group(const FleetRow& row) { return row.flagged ? 0 : row.error ? 1 : 2; }

void SortRows(std::vector<FleetRow>* rows) {
  std::sort(rows->begin(), rows->end(), [](const FleetRow& a, const FleetRow& b) {
    return Group(a) != Group(b) ? Group(a) < Group(b) : a.joint < b.joint;
  });
}

std::string CsvCell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::string Format(double value) {
  if (!std::isfinite(value)) return "";
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return text.str();
}

std::string Percent(double relative) {
  std::ostringstream text;
  text << std::showpos << std::fixed << std::setprecision(1) << 100.0 * relative << "%";
  return text.str();
}

// Names in the order they first appear over the rows.
template <typename Get>
std::vector<std::string> Union(const std::vector<FleetRow>& rows, Get get) {
  std::vector<std::string> names;
  for (const auto& row : rows) {
    for (const std::string& name : get(row)) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  return names;
}

}  // namespace

std::vector<FleetRow> ReadFleet(const std::string& folder, const DriftOptions& drift) {
  drift.Validate();
  if (!std::filesystem::is_directory(folder)) {
    throw std::invalid_argument(folder + ": not a folder of fleet results");
  }
  std::vector<std::filesystem::path> paths;
  for (const auto& item : std::filesystem::directory_iterator(folder)) {
    if (item.is_regular_file() && item.path().extension() == ".json") paths.push_back(item.path());
  }
  std::vector<FleetRow> rows;
  for (const auto& path : paths) {
    std::ifstream file(path);
    nlohmann::json record;
    try {
      record = nlohmann::json::parse(file);
    } catch (const nlohmann::json::parse_error& error) {
      throw std::invalid_argument(path.string() + ": not valid JSON (" + error.what() + ")");
    }
    if (!record.is_object() || record.value("kind", "") != kFleetRecordKind) {
      throw std::invalid_argument(path.string() + ": not a frictune fleet record (no \"kind\": \"" +
                                  kFleetRecordKind + "\")");
    }
    rows.push_back(RowFromRecord(record, path.string(), drift));
  }
  SortRows(&rows);
  return rows;
}

// What makes `row`'s record out of date for `entry`: the same test as batch's (the hashes
// of the log and the reference), in words; empty when the record is current.
std::string Staleness(const FleetRow& row, const ManifestEntry& entry) {
  const JointFiles files = ReadJointFiles(entry);
  std::vector<std::string> changes;
  if (files.data_hash != row.input.data_hash) {
    changes.push_back(row.data == entry.data
                          ? entry.data + " has changed since"
                          : "computed from " + row.data + ", not " + entry.data);
  }
  if (files.reference_hash != row.input.reference_hash) {
    changes.push_back("the reference has changed since");
  }
  return JoinText(changes, "; ");
}

std::vector<FleetRow> MatchManifest(const std::vector<FleetRow>& rows, const Manifest& manifest) {
  std::map<std::string, const FleetRow*> by_joint;
  for (const auto& row : rows) by_joint[row.joint] = &row;
  std::vector<FleetRow> matched;
  for (const auto& entry : manifest.entries) {
    const auto found = by_joint.find(entry.joint);
    const std::string stale = found == by_joint.end() ? "" : Staleness(*found->second, entry);
    if (found != by_joint.end() && stale.empty()) {
      matched.push_back(*found->second);
      continue;
    }
    FleetRow failed;
    failed.joint = entry.joint;
    failed.metadata = entry.metadata;
    failed.stale = !stale.empty();
    failed.error = manifest.source + ":" + std::to_string(entry.line) +
                   (failed.stale
                        ? ": stale result (" + stale + "); run frictune batch again"
                        : ": no result yet (its shard has not run, or stopped before this joint)");
    matched.push_back(failed);
  }
  SortRows(&matched);
  return matched;
}

nlohmann::json FleetToJson(const std::vector<FleetRow>& rows, const DriftOptions& drift) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& row : rows) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [name, value] : row.params) params[name] = value;
    nlohmann::json moved = nlohmann::json::object();
    for (const auto& [name, d] : row.drift) {
      moved[name] = {{"change", d.change},   {"relative", Number(d.relative)}, {"z", Number(d.z)},
                     {"flagged", d.flagged}, {"reference", d.reference},       {"value", d.value}};
    }
    nlohmann::json metadata = nlohmann::json::object();
    for (const auto& [column, value] : row.metadata) metadata[column] = value;
    nlohmann::json joint = {
        {"joint", row.joint},
        {"command", row.command},
        {"rms", row.rms ? nlohmann::json(*row.rms) : nlohmann::json(nullptr)},
        {"params", params},
        {"error", row.error ? nlohmann::json(*row.error) : nlohmann::json(nullptr)},
        {"flagged", row.flagged},
        {"stale", row.stale},
        {"drift", moved},
        {"metadata", metadata},
    };
    if (row.missing_effect) {
      joint["missing_effect"] = row.missing_effect->empty() ? nlohmann::json(nullptr)
                                                            : nlohmann::json(*row.missing_effect);
    }
    joints.push_back(joint);
  }
  const Counts counts = Count(rows);
  return {{"joints", joints},
          {"summary",
           {{"joints", rows.size()},
            {"failed", counts.failed},
            {"stale", counts.stale},
            {"flagged", counts.flagged},
            {"with_reference", counts.with_reference}}},
          {"drift_options",
           {{"z_threshold", drift.z_threshold}, {"relative_threshold", drift.relative_threshold}}}};
}

std::string FormatFleetCsv(const std::vector<FleetRow>& rows) {
  const auto metadata = Union(rows, [](const FleetRow& row) {
    std::vector<std::string> names;
    for (const auto& [column, value] : row.metadata) names.push_back(column);
    return names;
  });
  const auto params = Union(rows, [](const FleetRow& row) {
    std::vector<std::string> names;
    for (const auto& [name, value] : row.params) names.push_back(name);
    return names;
  });
  const auto drifted = Union(rows, [](const FleetRow& row) {
    std::vector<std::string> names;
    for (const auto& [name, d] : row.drift) names.push_back(name);
    return names;
  });
  const bool diagnosed = std::any_of(
      rows.begin(), rows.end(), [](const FleetRow& row) { return row.missing_effect.has_value(); });
  std::ostringstream csv;
  csv << "joint,flagged,error,rms";
  if (diagnosed) csv << ",missing_effect";
  for (const auto& column : metadata) csv << ',' << CsvCell(column);
  for (const auto& name : params) csv << ',' << name;
  for (const auto& name : drifted) csv << ",drift_" << name << "_change,drift_" << name << "_z";
  csv << ",moved\n";
  for (const auto& row : rows) {
    csv << CsvCell(row.joint) << ',' << (row.flagged ? "true" : "false") << ','
        << CsvCell(row.error.value_or("")) << ',' << (row.rms ? Format(*row.rms) : "");
    if (diagnosed) csv << ',' << CsvCell(row.missing_effect.value_or(""));
    for (const auto& column : metadata) {
      const auto found = std::find_if(row.metadata.begin(), row.metadata.end(),
                                      [&](const auto& entry) { return entry.first == column; });
      csv << ',' << (found == row.metadata.end() ? "" : CsvCell(found->second));
    }
    for (const auto& name : params) {
      const auto found = std::find_if(row.params.begin(), row.params.end(),
                                      [&](const auto& entry) { return entry.first == name; });
      const bool known = found != row.params.end() && found->second.is_number();
      csv << ',' << (known ? Format(found->second.get<double>()) : "");
    }
    std::string moved;
    for (const auto& name : drifted) {
      const auto found = row.drift.find(name);
      if (found == row.drift.end()) {
        csv << ",,";
        continue;
      }
      csv << ',' << Format(found->second.change) << ',' << Format(found->second.z);
      if (found->second.flagged) {
        moved += (moved.empty() ? "" : ";") + name + " " + Percent(found->second.relative);
      }
    }
    csv << ',' << CsvCell(moved) << '\n';
  }
  return csv.str();
}

std::string FormatFleetSummary(const std::vector<FleetRow>& rows, std::size_t max_listed) {
  const auto [failed, stale, flagged, with_reference] = Count(rows);
  std::ostringstream text;
  text << rows.size() << " joints: " << rows.size() - failed << " analysed, " << failed
       << " failed" << (stale > 0 ? " (" + std::to_string(stale) + " stale)" : "") << "; "
       << flagged << " of " << with_reference << " with a reference flagged for drift\n";
  // Diagnosed joints: how many lack which effect, the most common first.
  std::map<std::string, std::size_t> missing;
  for (const auto& row : rows) {
    if (row.missing_effect) ++missing[row.missing_effect->empty() ? "none" : *row.missing_effect];
  }
  if (!missing.empty()) {
    std::vector<std::pair<std::string, std::size_t>> counts(missing.begin(), missing.end());
    std::stable_sort(counts.begin(), counts.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    text << "missing effect:";
    for (const auto& [effect, count] : counts) text << ' ' << effect << ' ' << count << ';';
    text << '\n';
  }
  const auto listed = [&](std::size_t shown) { return max_listed == 0 || shown < max_listed; };
  std::size_t shown = 0;
  if (flagged > 0) text << "\nflagged (parameter: change, relative change, z):\n";
  for (const auto& row : rows) {
    if (!row.flagged) continue;
    if (!listed(shown++)) {
      text << "  ... and " << flagged - max_listed << " more\n";
      break;
    }
    text << "  " << row.joint;
    std::string separator = "  ";
    for (const auto& [name, d] : row.drift) {
      if (!d.flagged) continue;
      std::ostringstream part;
      part << std::showpos << std::setprecision(4) << d.change << std::noshowpos << " ("
           << Percent(d.relative) << ", z " << std::fixed << std::setprecision(1) << d.z << ")";
      text << separator << name << " " << part.str();
      separator = ", ";
    }
    // A diagnosed joint's drift may be an effect its fit lacks rather than wear.
    if (row.missing_effect && !row.missing_effect->empty()) {
      text << "; missing effect " << *row.missing_effect;
    }
    text << '\n';
  }
  shown = 0;
  if (failed > 0) text << "\nfailed:\n";
  for (const auto& row : rows) {
    if (!row.error) continue;
    if (!listed(shown++)) {
      text << "  ... and " << failed - max_listed << " more\n";
      break;
    }
    text << "  " << row.joint << ": " << *row.error << '\n';
  }
  return text.str();
}

}  // namespace frictune
