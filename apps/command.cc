#include "command.h"

#include <unistd.h>

#include <iostream>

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
                     "opens offline; 'frictune report' renders one from a saved --json)");
}

void WriteResult(const std::string& kind, const std::string& input, nlohmann::json result,
                 const std::string& json_path, const std::string& report_path) {
  StampRun(kind, StoredCommandLine(), input, &result);
  if (!json_path.empty()) WriteFileAtomically(json_path, result.dump(2) + "\n");
  if (!report_path.empty()) WriteFileAtomically(report_path, RenderHtmlReport({result}));
}

void AddDriveOptions(CLI::App& command, Drive* drive) {
  command.add_option("--gear-ratio", drive->gear_ratio,
                     "Total transmission ratio i1 (torque = i1*eta1*kT*current)")
      ->capture_default_str();
  command.add_option("--efficiency", drive->efficiency, "Reducer efficiency eta1 in (0, 1]")
      ->capture_default_str();
  command.add_option("--torque-constant", drive->torque_constant,
                     "Motor torque constant kT [N*m/A]")
      ->capture_default_str();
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
