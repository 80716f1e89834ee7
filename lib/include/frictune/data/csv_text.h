#pragma once

#include <string>
#include <vector>

namespace frictune {

// One line of CSV text that holds cells: its 1-based line number and its cells, each
// trimmed of blanks.
struct CsvLine {
  int line = 0;
  std::vector<std::string> cells;
};

// The lines of comma-separated text that hold cells: lines starting with '#' and blank
// lines are skipped, and a UTF-8 byte-order mark before the first line (spreadsheets
// write one) is dropped. Cells are not quoted: a comma always separates.
std::vector<CsvLine> SplitCsvText(const std::string& text);

// The whole content of a file; throws DataError "PATH: cannot open file (reason)".
std::string ReadTextFile(const std::string& path);

// Throws DataError with the message "SOURCE:LINE:COLUMN: message", LINE and COLUMN left
// out where they are 0.
[[noreturn]] void ThrowDataError(const std::string& source, int line, int column,
                                 const std::string& message);

}  // namespace frictune
