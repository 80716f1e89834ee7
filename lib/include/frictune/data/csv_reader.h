#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "frictune/data/drive.h"
#include "frictune/data/measurements.h"

namespace frictune {

// Thrown for unusable measurement files. what() is one line in the form
// "FILE:LINE:COLUMN: message" (LINE and COLUMN only where they apply).
class DataError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Reads a measurement CSV per the contract in docs/ARCHITECTURE.md: '#' comments and
// blank lines are skipped, the first other line is the header, `speed` and one of
// `current` or `torque` are required. Current is converted to torque by `drive`
// (a `torque` column wins when both are present). Rows with zero speed are dropped and
// reported in `warnings`, one line each group. Throws DataError for anything else.
Measurements ReadMeasurementsCsv(const std::string& path, const Drive& drive,
                                 std::vector<std::string>* warnings);

// Same, from text already in memory; `source` names it in messages.
Measurements ParseMeasurementsCsv(const std::string& text, const std::string& source,
                                  const Drive& drive, std::vector<std::string>* warnings);

// Writes `speed` and the torque values under the header `value_column` ("torque", or
// "current" when they have been converted to amperes), then the signals, with a '#'
// comment block first.
std::string FormatMeasurementsCsv(const Measurements& data,
                                  const std::vector<std::string>& comments,
                                  const std::string& value_column = "torque");

}  // namespace frictune
