#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace frictune {

// frictune's version, e.g. "0.1.0" (the project version of the build).
const char* FrictuneVersion();

// Marks a result JSON with what made it, for its report's header and for `frictune report`:
// adds "kind" (the command: identify, compare, simulate, ...) and "run": {command (the
// command line), input (the data or configuration file, may be empty), version, date
// (UTC, ISO 8601)}.
void StampRun(const std::string& kind, const std::string& command_line,
              const std::string& input, nlohmann::json* result);

}  // namespace frictune
