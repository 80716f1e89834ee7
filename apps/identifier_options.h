#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "frictune/data/csv_reader.h"
#include "frictune/data/drive.h"
#include "frictune/data/measurements.h"
#include "command.h"
#include "frictune/identify/identify_input.h"
#include "frictune/identify/pipeline.h"

namespace frictune::cli {

// What identify and compare share: the data file, the drive, the search box and the
// settings of every identification method.
struct IdentifierSettings {
  std::string data_path;
  Drive drive;
  CsvReadOptions csv;
  std::vector<std::string> bounds;  // NAME=LOWER:UPPER
  std::string effects;              // --add EFFECT[,EFFECT...]
  PipelineOptions pipeline;
  std::string json_path;
  std::string report_path;
  bool quiet = false;
};

// Adds what decides the fit of one log: --add, --bound, the drive, --flip-sign, --seed,
// --preset and the GA, Ceres and NLopt options.
void AddFitOptions(CLI::App& command, IdentifierSettings* settings);

// Adds DATA.csv, --json, --report, --quiet and the fit options.
void AddIdentifierOptions(CLI::App& command, IdentifierSettings* settings);

// After parsing, for the methods chosen: a GA too small for its islands is a usage error
// that says what to change (throws CLI::ValidationError naming --population), then the
// methods are checked (CheckMethods, naming `methods_option`), and each option given for
// a kind of stage none of the methods has is a printed warning.
void CheckOptionsApply(const CLI::App& command, const std::string& methods_option,
                       const std::vector<std::string>& methods, const IdentifierSettings& settings);

// Whether any method's result depends on --seed: a GA stage or a stochastic NLopt
// algorithm (random starts or a random population). A deterministic method prints no seed.
bool MethodsUseSeed(const std::vector<std::string>& methods);

// Before a run: the NLopt seed follows --seed, and the GA reports its progress to
// `progress` (which must outlive the run).
void PrepareRun(Progress* progress, IdentifierSettings* settings);

// Builds each method's pipeline to check it, so that a bad method string, or a method
// that does not apply to the --add model (separable on lugre), is a usage error (exit 2)
// found while parsing; throws CLI::ValidationError naming `option`.
void CheckMethods(const std::string& option, const std::vector<std::string>& methods,
                  const IdentifierSettings& settings);

// Reads the data (printing its warnings), builds the model from --add and its search box
// from the defaults and --bound, and warns about effects the data cannot determine (a
// temperature effect on data at one temperature). Throws DataError for the data,
// UsageError naming a bad --add or --bound.
using LoadedProblem = IdentifyInput;
LoadedProblem LoadProblem(const IdentifierSettings& settings);

}  // namespace frictune::cli
