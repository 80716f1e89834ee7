#include "frictune/data/csv_reader.h"

#include "frictune/data/csv_text.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <deque>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

// Cells longer than this are quoted as an excerpt: a message stays one readable line even
// when a file holds a megabyte in one cell.
constexpr std::size_t kExcerptLength = 40;
// Column names listed in a "the header has: ..." message before it says how many more.
constexpr std::size_t kListedNames = 12;
// The largest magnitude a cell may hold: the model and J_e (eq. 29) square speeds and
// torques and sum the squares, and squares of residuals up to 1e100 (times any factor
// of the model up to 1e50) summed over 1e8 rows stay below the largest double
// (1.8e308), so no fit overflows to infinity or NaN.
constexpr double kLargestMagnitude = 1e100;

std::string Excerpt(std::string_view text) {
  if (text.size() <= kExcerptLength) return std::string(text);
  return std::string(text.substr(0, kExcerptLength)) + "... (" + std::to_string(text.size()) +
         " characters)";
}

std::string Quote(std::string_view text) { return "'" + Excerpt(text) + "'"; }

std::string_view Trim(std::string_view text) {
  const char* blanks = " \t";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

[[noreturn]] void Fail(const std::string& source, int line, std::size_t column,
                       const std::string& message) {
  ThrowDataError(source, line, static_cast<int>(column), message);
}

// One line's cells, trimmed, with RFC 4180 quotes removed: a cell that starts with '"'
// runs to the matching '"' (a doubled '""' inside is one quote) and may hold the
// delimiter. Unquoted cells are views into the line; quoted ones live in `storage_`, a
// deque so that a view stays valid while later cells are added.
class CellSplitter {
 public:
  const std::vector<std::string_view>& Split(std::string_view line, char delimiter,
                                             const std::string& source, int line_number) {
    cells_.clear();
    storage_.clear();
    std::size_t start = 0;
    while (true) {
      std::size_t first = start;
      while (first < line.size() && (line[first] == ' ' || line[first] == '\t')) ++first;
      std::size_t end = 0;
      if (first < line.size() && line[first] == '"') {
        std::string cell;
        std::size_t i = first + 1;
        while (true) {
          if (i >= line.size()) {
            Fail(source, line_number, cells_.size() + 1,
                 "unterminated quote (a quoted cell must end with '\"' on the same line)");
          }
          if (line[i] == '"') {
            if (i + 1 < line.size() && line[i + 1] == '"') {
              cell += '"';
              i += 2;
              continue;
            }
            break;
          }
          cell += line[i++];
        }
        end = line.find(delimiter, i + 1);
        const std::string_view after =
            Trim(line.substr(i + 1, end == std::string_view::npos ? end : end - i - 1));
        if (!after.empty()) {
          Fail(source, line_number, cells_.size() + 1,
               "text " + Quote(after) + " after the closing quote of a cell");
        }
        storage_.push_back(std::move(cell));
        cells_.push_back(storage_.back());
      } else {
        end = line.find(delimiter, start);
        cells_.push_back(
            Trim(line.substr(start, end == std::string_view::npos ? end : end - start)));
      }
      if (end == std::string_view::npos) break;
      start = end + 1;
    }
    return cells_;
  }

 private:
  std::vector<std::string_view> cells_;
  std::deque<std::string> storage_;
};

// The decimal mark of a semicolon-separated file, decided by the first cell that shows
// one, so that a file mixing "0,5" and "0.5" is refused rather than half misread.
struct DecimalMark {
  char mark = 0;  // 0 until a cell shows ',' or '.'
  int line = 0;
  std::size_t column = 0;
};

double ParseCell(std::string_view cell, bool semicolons, DecimalMark* decimal,
                 const std::string& source, int line, std::size_t column,
                 const std::string& column_name) {
  if (cell.empty()) Fail(source, line, column, "empty cell in column '" + column_name + "'");
  const std::string_view typed = cell;  // as in the file, for messages
  std::string rewritten;
  if (semicolons) {
    const bool comma = cell.find(',') != std::string_view::npos;
    const bool point = cell.find('.') != std::string_view::npos;
    if (comma && point) {
      Fail(source, line, column,
           Quote(cell) + " has both ',' and '.'; thousands separators are not read: write the "
                         "number without them (e.g. 1234,5)");
    }
    if (comma || point) {
      const char mark = comma ? ',' : '.';
      if (decimal->mark == 0) {
        *decimal = {mark, line, column};
      } else if (decimal->mark != mark) {
        Fail(source, line, column,
             Quote(cell) + " has a decimal '" + mark + "' while line " +
                 std::to_string(decimal->line) + " column " + std::to_string(decimal->column) +
                 " has a decimal '" + decimal->mark +
                 "': use one decimal mark throughout the file");
      }
    }
    if (comma) {
      rewritten.assign(cell);
      rewritten[rewritten.find(',')] = '.';
      cell = rewritten;
    }
  }
  double value = 0.0;
  switch (ParseNumber(cell, &value)) {
    case NumberParse::kOk:
      if (std::abs(value) > kLargestMagnitude) {
        Fail(source, line, column,
             Quote(typed) + " is too large: frictune squares the values and sums the squares, "
                            "so a value must lie within +-1e100 (rescale the column's unit)");
      }
      return value;
    case NumberParse::kOutOfRange:
      Fail(source, line, column, Quote(typed) + " is out of the range of a double");
    case NumberParse::kNotFinite:
      Fail(source, line, column, Quote(typed) + " is not a finite number");
    case NumberParse::kNotANumber:
      break;
  }
  Fail(source, line, column, Quote(typed) + " is not a number");
}

std::string ListLines(const std::vector<int>& lines) {
  std::ostringstream text;
  const std::size_t shown = std::min<std::size_t>(lines.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) text << (i ? ", " : "") << lines[i];
  if (lines.size() > shown) text << ", ...";
  return text.str();
}

std::string ListNames(const std::vector<std::string>& names) {
  std::string list;
  const std::size_t shown = std::min(names.size(), kListedNames);
  for (std::size_t i = 0; i < shown; ++i) list += (i ? ", " : "") + Excerpt(names[i]);
  if (names.size() > shown) {
    list += ", ... (" + std::to_string(names.size()) + " columns in all)";
  }
  return list;
}

// The delimiter, from the header line: ';' when it separates the names and no ',' does
// (as spreadsheets with a decimal comma write), else ','.
char DetectDelimiter(std::string_view header) {
  bool quoted = false, comma = false, semicolon = false;
  for (char c : header) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    comma = comma || c == ',';
    semicolon = semicolon || c == ';';
  }
  return semicolon && !comma ? ';' : ',';
}

// Friction opposes motion, so on a sweep the torque has the sign of the speed. A file
// where most rows disagree was recorded with the opposite convention.
void CheckSignConvention(const Measurements& data, const std::string& source, bool flipped) {
  std::size_t opposite = 0, first_line = 0;
  for (std::size_t r = 0; r < data.size(); ++r) {
    if (data.speed[r] * data.torque[r] < 0.0) {
      if (opposite++ == 0) first_line = data.line[r];
    }
  }
  if (2 * opposite > data.size()) {
    Fail(source, static_cast<int>(first_line), 0,
         std::to_string(opposite) + " of " + std::to_string(data.size()) +
             " rows have a torque of the opposite sign to the speed, but friction opposes "
             "motion: " +
             (flipped ? std::string("the sign was flipped on request, and these rows look right "
                                    "unflipped: read the file without --flip-sign")
                      : std::string("the file looks recorded with the opposite sign convention; "
                                    "read it with the sign of the torque (or current) flipped "
                                    "(frictune: --flip-sign)")));
  }
}

}  // namespace

Measurements ParseMeasurementsCsv(const std::string& text, const std::string& source,
                                  const Drive& drive, std::vector<std::string>* warnings,
                                  const CsvReadOptions& options) {
  drive.Validate();
  std::string_view rest(text);
  // Spreadsheets often start UTF-8 files with a byte-order mark; it is not data.
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
  int line_number = 0;
  int header_line = 0;
  char delimiter = ',';
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  std::vector<int> row_lines;
  CellSplitter splitter;
  DecimalMark decimal;

  while (!rest.empty()) {
    // Lines end in "\n", "\r\n" or a lone "\r" (old spreadsheet exports).
    const std::size_t end = rest.find_first_of("\r\n");
    const std::string_view raw = rest.substr(0, end);
    if (end == std::string_view::npos) {
      rest = {};
    } else {
      rest.remove_prefix(end + (rest[end] == '\r' && end + 1 < rest.size() &&
                                        rest[end + 1] == '\n'
                                    ? 2
                                    : 1));
    }
    ++line_number;
    const std::string_view line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) delimiter = DetectDelimiter(line);
    std::vector<std::string_view> cells = splitter.Split(line, delimiter, source, line_number);
    if (header.empty()) {
      header_line = line_number;
      // A trailing delimiter adds no column.
      while (cells.size() > 1 && cells.back().empty()) cells.pop_back();
      std::unordered_map<std::string_view, std::size_t> seen;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) Fail(source, line_number, c + 1, "empty column name in header");
        double ignored = 0.0;
        if (ParseNumber(cells[c], &ignored) == NumberParse::kOk) {
          Fail(source, line_number, c + 1,
               "expected a header line naming the columns, found the number " +
                   Quote(cells[c]));
        }
        const auto [earlier, inserted] = seen.emplace(cells[c], c);
        if (!inserted) {
          Fail(source, line_number, c + 1,
               "duplicate column " + Quote(cells[c]) + " (also column " +
                   std::to_string(earlier->second + 1) + ")");
        }
      }
      header.assign(cells.begin(), cells.end());
      columns.assign(header.size(), {});
      continue;
    }
    // Trailing delimiters beyond the header's columns carry no data.
    while (cells.size() > header.size() && cells.back().empty()) cells.pop_back();
    if (cells.size() != header.size()) {
      const std::size_t column = std::min(cells.size(), header.size()) + 1;
      std::string message = "row has " + std::to_string(cells.size()) +
                            " fields, the header has " + std::to_string(header.size());
      if (delimiter == ',' && line.find(';') != std::string_view::npos) {
        message += "; the row holds ';', so the file looks semicolon-separated: separate "
                   "the header's names with ';' too (decimal commas are then read), or "
                   "export with ',' between fields and '.' as the decimal mark";
      }
      Fail(source, line_number, column, message);
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      columns[c].push_back(ParseCell(cells[c], delimiter == ';', &decimal, source, line_number,
                                     c + 1, header[c]));
    }
    row_lines.push_back(line_number);
  }
  if (line_number == 0) Fail(source, 0, 0, "file is empty");
  if (header.empty()) Fail(source, 0, 0, "no header line (the file holds only comments)");

  auto find_column = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return static_cast<int>(c);
    }
    return -1;
  };
  const int speed_column = find_column("speed");
  const int torque_column = find_column("torque");
  const int current_column = find_column("current");
  // "; 'sped' may be 'speed' misspelt" when a column of the header looks like one wanted.
  auto misspelt = [&header](const std::vector<std::string>& wanted) {
    const std::string note = MisspeltColumn(wanted, header);
    return note.empty() ? note : "; " + note;
  };
  if (speed_column < 0) {
    Fail(source, header_line, 0,
         "missing required column 'speed' (the header has: " + ListNames(header) +
             misspelt({"speed"}) + ")");
  }
  if (torque_column < 0 && current_column < 0) {
    Fail(source, header_line, 0,
         "missing required column: one of 'torque' or 'current' (the header has: " +
             ListNames(header) + misspelt({"torque", "current"}) + ")");
  }
  if (row_lines.empty()) Fail(source, header_line, 0, "header but no data rows");
  if (torque_column >= 0 && current_column >= 0 && warnings) {
    warnings->push_back(source + ": both 'torque' and 'current' are present; using 'torque'");
  }

  const double sign = options.flip_sign ? -1.0 : 1.0;
  Measurements data;
  data.source = source;
  data.speed.reserve(row_lines.size());
  data.torque.reserve(row_lines.size());
  data.line.reserve(row_lines.size());
  std::vector<int> zero_speed_lines;
  for (std::size_t r = 0; r < row_lines.size(); ++r) {
    const double speed = columns[speed_column][r];
    if (speed == 0.0) {
      zero_speed_lines.push_back(row_lines[r]);
      continue;
    }
    data.speed.push_back(speed);
    data.torque.push_back(sign * (torque_column >= 0
                                      ? columns[torque_column][r]
                                      : drive.TorquePerAmpere() * columns[current_column][r]));
    data.line.push_back(row_lines[r]);
  }
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (static_cast<int>(c) == speed_column || static_cast<int>(c) == torque_column) continue;
    std::vector<double>& signal = data.signals[header[c]];
    signal.reserve(data.size());
    for (std::size_t r = 0; r < row_lines.size(); ++r) {
      if (columns[speed_column][r] != 0.0) signal.push_back(columns[c][r]);
    }
    std::vector<double>().swap(columns[c]);  // a column's memory goes as soon as it is kept
  }
  if (!zero_speed_lines.empty() && warnings) {
    warnings->push_back(source + ": dropped " + std::to_string(zero_speed_lines.size()) +
                        " row(s) with zero speed, where friction is not defined by a steady "
                        "speed (line " + ListLines(zero_speed_lines) + ")");
  }
  if (data.size() == 0) Fail(source, 0, 0, "no rows with non-zero speed");
  CheckSignConvention(data, source, options.flip_sign);
  return data;
}

Measurements ReadMeasurementsCsv(const std::string& path, const Drive& drive,
                                 std::vector<std::string>* warnings,
                                 const CsvReadOptions& options) {
  return ParseMeasurementsCsv(ReadTextFile(path), path, drive, warnings, options);
}

std::string FormatMeasurementsCsv(const Measurements& data,
                                  const std::vector<std::string>& comments,
                                  const std::string& value_column) {
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const auto& comment : comments) text << "# " << comment << '\n';
  text << "speed," << value_column;
  for (const auto& [name, values] : data.signals) text << ',' << name;
  text << '\n';
  for (std::size_t r = 0; r < data.size(); ++r) {
    text << data.speed[r] << ',' << data.torque[r];
    for (const auto& [name, values] : data.signals) text << ',' << values[r];
    text << '\n';
  }
  return text.str();
}

}  // namespace frictune
