#pragma once

#include <functional>

#include <CLI/CLI.hpp>

#include "frictune/data/drive.h"

namespace frictune::cli {

// A subcommand's work, chosen while parsing and run after it; returns the exit code.
using Runner = std::function<int()>;

void AddIdentifyCommand(CLI::App& app, Runner* runner);
void AddCompareCommand(CLI::App& app, Runner* runner);
void AddGenerateCommand(CLI::App& app, Runner* runner);
void AddSimulateCommand(CLI::App& app, Runner* runner);
void AddBatchCommand(CLI::App& app, Runner* runner);
void AddMergeCommand(CLI::App& app, Runner* runner);

// --gear-ratio, --efficiency and --torque-constant, for commands that read current.
void AddDriveOptions(CLI::App& command, Drive* drive);

// Prints warnings to stderr, one "warning: ..." line each.
void PrintWarnings(const std::vector<std::string>& warnings);

// Progress on stderr, overwriting one line, only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(bool enabled);
  ~Progress();
  void Update(const std::string& text);

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace frictune::cli
