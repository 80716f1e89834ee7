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

struct CsvReadOptions {
  // Negate torque (or current): for drives that record the opposite sign convention,
  // where the torque that opposes a positive speed is negative.
  bool flip_sign = false;
};

// Reads a measurement CSV per the contract in docs/ARCHITECTURE.md: '#' comments and
// blank lines are skipped, the first other line is the header, `speed` and one of
// `current` or `torque` are required. Current is converted to torque by `drive`
// (a `torque` column wins when both are present). Rows with zero speed are dropped and
// reported in `warnings`, one line each group. Throws DataError for anything else.
//
// What spreadsheets and drive software write is read as meant: a byte-order mark, lines
// ending in "\n", "\r\n" or "\r", blanks around cells, quoted cells ("speed","torque"),
// trailing delimiters, and a header separated by ';' (then the numbers may use a decimal
// comma, "0,5"; a file mixing ',' and '.' as the decimal mark, or a number with a
// thousands separator, is refused). Friction opposes motion: when most rows have a torque
// of the opposite sign to the speed, the file is refused with a hint to flip the sign
// rather than fitted as negative friction. Cells in messages are quoted as short excerpts.
Measurements ReadMeasurementsCsv(const std::string& path, const Drive& drive,
                                 std::vector<std::string>* warnings,
                                 const CsvReadOptions& options = {});

// Same, from text already in memory; `source` names it in messages.
Measurements ParseMeasurementsCsv(const std::string& text, const std::string& source,
                                  const Drive& drive, std::vector<std::string>* warnings,
                                  const CsvReadOptions& options = {});

// Writes `speed` and the torque values under the header `value_column` ("torque", or
// "current" when they have been converted to amperes), then the signals, with a '#'
// comment block first.
std::string FormatMeasurementsCsv(const Measurements& data,
                                  const std::vector<std::string>& comments,
                                  const std::string& value_column = "torque");

}  // namespace frictune
