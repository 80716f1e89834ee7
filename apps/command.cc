#include "command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"

#include "frictune/report/html_report.h"
#include "frictune/report/output_file.h"
#include "frictune/report/run_info.h"

namespace frictune::cli {
namespace {

std::string& StoredCommandLine() {
  static std::string line;
  return line;
}

}  // namespace

// Shown in a report's header so that a reader can run the command again: arguments with
// spaces or shell characters are quoted.
void SetCommandLine(int argc, char** argv) {
  std::string line = "frictune";
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    const bool plain = argument.find_first_of(" \t'\"\\$") == std::string::npos && !argument.empty();
    line += " " + (plain ? argument : "'" + argument + "'");
  }
  StoredCommandLine() = line;
}

void AddReportOption(CLI::App& command, std::string* path) {
  command.add_option("--report", *path,
                     "Also write an interactive HTML report to FILE.html (self-contained,\n"
                     "opens offline; 'frictune report' renders one from a saved --json)")
      ->check(OutputFile());
}

void WriteResult(const std::string& kind, const std::string& input, nlohmann::json result,
                 const std::string& json_path, const std::string& report_path) {
  StampRun(kind, StoredCommandLine(), input, &result);
  if (!json_path.empty()) WriteFileAtomically(json_path, result.dump(2) + "\n");
  if (!report_path.empty()) WriteFileAtomically(report_path, RenderHtmlReport({result}));
}

namespace {

// A finite number that `accept` takes, or the message "must be a finite number <rule>,
// while '<text>' was given"; `name` is the rule in --help.
CLI::Validator NumberRule(bool (*accept)(double), const std::string& rule,
                          const std::string& name) {
  return CLI::Validator(
      [accept, rule](std::string& text) -> std::string {
        double value = 0.0;
        if (ParseNumber(text, &value) != NumberParse::kOk || !accept(value)) {
          return "must be a finite number " + rule + ", while '" + text + "' was given";
        }
        return "";
      },
      name);
}

// Checks one drive value while parsing, with Drive::Validate on a default drive that has
// only this field changed, so a bad value is a usage error naming the option.
CLI::Validator DriveCheck(double Drive::*field) {
  return CLI::Validator(
      [field](std::string& text) -> std::string {
        Drive drive;
        if (ParseNumber(text, &(drive.*field)) != NumberParse::kOk) {
          return "'" + text + "' is not a finite number";
        }
        try {
          drive.Validate();
        } catch (const std::invalid_argument& error) {
          return error.what();
        }
        return "";
      },
      "");
}

}  // namespace

CLI::Validator Positive() {
  return NumberRule([](double value) { return value > 0.0; }, "> 0", "POSITIVE");
}
CLI::Validator NonNegative() {
  return NumberRule([](double value) { return value >= 0.0; }, ">= 0", "NONNEGATIVE");
}
CLI::Validator Probability() {
  return NumberRule([](double value) { return value >= 0.0 && value <= 1.0; }, "from 0 to 1",
                    "in [0, 1]");
}

CLI::Validator WholeNumber(std::uint64_t min, std::uint64_t max) {
  const bool open = max == kLargestInt || max == kLargestInt64 || max == kLargestUint64;
  std::string name = "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (open && min <= 1) name = min == 0 ? (max == kLargestUint64 ? "" : "NONNEGATIVE") : "POSITIVE";
  const std::string rule = "must be a whole number from " + std::to_string(min) + " to " +
                           std::to_string(max) + ", while '";
  return CLI::Validator(
      [min, max, rule](std::string& text) -> std::string {
        return ParseWholeNumber(text, min, max) ? "" : rule + text + "' was given";
      },
      name);
}

CLI::Validator OneOf(const std::vector<std::string>& choices) {
  const std::string listed = JoinText(choices, ", ");
  return CLI::Validator(
      [choices, listed](std::string& text) -> std::string {
        if (std::find(choices.begin(), choices.end(), text) != choices.end()) return "";
        const std::string suggestion = DidYouMean(text, choices);
        return "must be one of " + listed + ", while '" + text + "' was given" +
               (suggestion.empty() ? "" : "; " + suggestion);
      },
      "{" + JoinText(choices, ",") + "}");
}

CLI::Validator OutputFile() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::filesystem::path path(text);
        std::error_code error;
        if (std::filesystem::is_directory(path, error)) {
          return "is a folder, while a file to write is expected ('" + text + "' was given)";
        }
        const std::filesystem::path folder =
            path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
        if (!std::filesystem::is_directory(folder, error)) {
          return "its folder " + folder.string() + " does not exist, while '" + text +
                 "' was given";
        }
        return "";
      },
      "FILE");
}

void AddDriveOptions(CLI::App& command, Drive* drive) {
  command.add_option("--gear-ratio", drive->gear_ratio,
                     "Total transmission ratio i1 (torque = i1*eta1*kT*current)")
      ->check(DriveCheck(&Drive::gear_ratio))
      ->capture_default_str();
  command.add_option("--efficiency", drive->efficiency, "Reducer efficiency eta1 in (0, 1]")
      ->check(DriveCheck(&Drive::efficiency))
      ->capture_default_str();
  command.add_option("--torque-constant", drive->torque_constant,
                     "Motor torque constant kT [N*m/A]")
      ->check(DriveCheck(&Drive::torque_constant))
      ->capture_default_str();
}

std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const auto& warning : warnings) std::cerr << "warning: " << warning << '\n';
}

Progress::Progress(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}

Progress::~Progress() {
  if (shown_) std::cerr << "\r\033[K" << std::flush;
}

void Progress::Update(const std::string& text) {
  if (!enabled_) return;
  std::cerr << "\r\033[K" << text << std::flush;
  shown_ = true;
}

}  // namespace frictune::cli
