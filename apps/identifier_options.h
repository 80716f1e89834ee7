#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "frictune/data/drive.h"
#include "frictune/data/measurements.h"
#include "command.h"
#include "frictune/fleet/identify_joint.h"
#include "frictune/identify/pipeline.h"

namespace frictune::cli {

// What identify and compare share: the data file, the drive, the search box and the
// settings of every identification method.
struct IdentifierSettings {
  std::string data_path;
  Drive drive;
  std::vector<std::string> bounds;  // NAME=LOWER:UPPER
  PipelineOptions pipeline;
  std::string json_path;
  bool quiet = false;
};

// Adds what decides the fit of one log: --bound, the drive, --seed and the GA, Ceres and
// NLopt options.
void AddFitOptions(CLI::App& command, IdentifierSettings* settings);

// Adds DATA.csv, --json, --quiet and the fit options.
void AddIdentifierOptions(CLI::App& command, IdentifierSettings* settings);

// Before a run: the NLopt seed follows --seed, and the GA reports its progress to
// `progress` (which must outlive the run).
void PrepareRun(Progress* progress, IdentifierSettings* settings);

// Builds each method's pipeline to check it, so that a bad method string is a usage error
// (exit 2) found while parsing; throws CLI::ValidationError naming `option`.
void CheckMethods(const std::string& option, const std::vector<std::string>& methods,
                  const PipelineOptions& options);

// Reads the data (printing its warnings) and builds the search box from the defaults and
// --bound. Throws DataError or std::invalid_argument.
using LoadedProblem = IdentifyInput;
LoadedProblem LoadProblem(const IdentifierSettings& settings);

}  // namespace frictune::cli
