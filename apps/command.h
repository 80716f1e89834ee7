#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "frictune/data/drive.h"

namespace frictune::cli {

// A bad command-line value found only when the run starts (e.g. a --bound that the data's
// default box makes empty): main prints it like a parse error and exits 2. The message
// names the option and the value.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A subcommand's work, chosen while parsing and run after it; returns the exit code.
using Runner = std::function<int()>;

void AddIdentifyCommand(CLI::App& app, Runner* runner);
void AddCompareCommand(CLI::App& app, Runner* runner);
void AddGenerateCommand(CLI::App& app, Runner* runner);
void AddSimulateCommand(CLI::App& app, Runner* runner);
void AddTuneCommand(CLI::App& app, Runner* runner);

// --gear-ratio, --efficiency and --torque-constant, for commands that read current.
void AddDriveOptions(CLI::App& command, Drive* drive);

// One number through a printf format, e.g. Format("%.3f s", 1.5).
std::string Format(const char* format, double value);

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
