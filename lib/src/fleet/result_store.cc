#include "frictune/fleet/result_store.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "frictune/report/output_file.h"

namespace frictune {

const char* const kFleetRecordKind = "frictune-fleet-record";

nlohmann::json JointInput::ToJson() const {
  return {{"command", command},
          {"options", options},
          {"data_hash", data_hash},
          {"reference_hash", reference_hash}};
}

JointInput JointInput::FromJson(const nlohmann::json& json) {
  const auto text = [&json](const char* key) {
    return json.is_object() && json.contains(key) && json.at(key).is_string()
               ? json.at(key).get<std::string>()
               : std::string();
  };
  return {text("command"), text("options"), text("data_hash"), text("reference_hash")};
}

bool JointInput::operator==(const JointInput& other) const {
  return command == other.command && options == other.options && data_hash == other.data_hash &&
         reference_hash == other.reference_hash;
}

ResultStore::ResultStore(std::string folder) : folder_(std::move(folder)) {
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error || !std::filesystem::is_directory(folder_)) {
    throw std::runtime_error(folder_ + ": cannot create the result folder (" +
                             (error ? error.message() : "not a folder") + ")");
  }
}

std::string ResultStore::PathOf(const std::string& joint) const {
  return (std::filesystem::path(folder_) / (joint + ".json")).string();
}

bool ResultStore::IsCurrent(const std::string& joint, const JointInput& input) const {
  // Anything but a file where the record goes (a folder, say) is no record; writing one
  // then fails naming the path.
  const std::string path = PathOf(joint);
  if (!std::filesystem::is_regular_file(path)) return false;
  std::ifstream file(path);
  if (!file) return false;
  const nlohmann::json record = nlohmann::json::parse(file, nullptr, /*allow_exceptions=*/false);
  return record.is_object() && record.value("kind", "") == kFleetRecordKind &&
         record.value("joint", "") == joint && record.contains("input") &&
         record.at("input") == input.ToJson();
}

void ResultStore::Write(const ManifestEntry& entry, const JointInput& input,
                        const nlohmann::json& result, const std::string& error,
                        const nlohmann::json& reference) const {
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& [column, value] : entry.metadata) metadata[column] = value;
  const nlohmann::json record = {
      {"kind", kFleetRecordKind},
      {"joint", entry.joint},
      {"line", entry.line},
      {"data", entry.data},
      {"metadata", metadata},
      {"command", input.command},
      {"input", input.ToJson()},
      {"result", error.empty() ? result : nlohmann::json(nullptr)},
      {"error", error.empty() ? nlohmann::json(nullptr) : nlohmann::json(error)},
      {"reference", reference},
  };
  WriteFileAtomically(PathOf(entry.joint), record.dump(1) + "\n");
}

}  // namespace frictune
