#include "command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "frictune/data/parse_number.h"

namespace frictune::cli {

namespace {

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
