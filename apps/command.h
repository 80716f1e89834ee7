#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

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
void AddReportCommand(CLI::App& app, Runner* runner);

// The command line frictune was started with, for the header of a report; main sets it.
void SetCommandLine(int argc, char** argv);

// --report FILE.html, the interactive page of a command's result.
void AddReportOption(CLI::App& command, std::string* path);

// Stamps `result` with its kind and run (report/run_info.h), then writes it as JSON to
// `json_path` and as an HTML report to `report_path`, each only when not empty.
void WriteResult(const std::string& kind, const std::string& input, nlohmann::json result,
                 const std::string& json_path, const std::string& report_path);
void AddEffectsCommand(CLI::App& app, Runner* runner);
void AddDiagnoseCommand(CLI::App& app, Runner* runner);
void AddBatchCommand(CLI::App& app, Runner* runner);
void AddMergeCommand(CLI::App& app, Runner* runner);

// Rules for a number option, checked while parsing so that a bad value is a usage error
// naming the option: "--noise: must be a finite number >= 0, while '-1' was given".
// (CLI11's PositiveNumber and NonNegativeNumber print their range up to the largest
// double, 300 digits, and they and CLI::Range let "nan" through.) --help shows them as
// POSITIVE, NONNEGATIVE and in [0, 1].
CLI::Validator Positive();     // finite and > 0
CLI::Validator NonNegative();  // finite and >= 0
CLI::Validator Probability();  // in [0, 1]

// The rule of an integer option, checked while parsing: "--population: must be a whole
// number from 2 to 1000000, while '2.5' was given". Without it CLI11 wraps a seed of -3
// round to 2^64 - 3, saturates one beyond 2^64 and refuses 2.5 with "Could not
// convert". Digits only: "1e5" and "+5" are refused with the same message. --help shows
// the range, or POSITIVE and NONNEGATIVE when `max` is the type's largest value, and
// nothing for 0 to the largest uint64 (a seed: UINT says it).
CLI::Validator WholeNumber(std::uint64_t min, std::uint64_t max);
inline constexpr std::uint64_t kLargestInt = std::numeric_limits<int>::max();
inline constexpr std::uint64_t kLargestInt64 = std::numeric_limits<std::int64_t>::max();
inline constexpr std::uint64_t kLargestUint64 = std::numeric_limits<std::uint64_t>::max();

// The rule of an option that takes one of a few words, checked while parsing:
// "--controller: must be one of anftsm, smc, tsm, ntsm, pid, while 'anftms' was given; did
// you mean anftsm?". --help shows the words as CLI::IsMember does, {anftsm,smc,...}.
CLI::Validator OneOf(const std::vector<std::string>& choices);

// The rule of an option naming a file to write, checked while parsing so that a long run
// does not end in "cannot write": "--json: its folder /no/such does not exist, while
// '/no/such/fit.json' was given". The file itself need not exist; a folder is refused.
CLI::Validator OutputFile();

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
