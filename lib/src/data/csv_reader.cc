#include "frictune/data/csv_reader.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "frictune/data/csv_text.h"
#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

double ParseCell(const std::string& cell, const std::string& source, int line, int column,
                 const std::string& column_name) {
  if (cell.empty()) {
    ThrowDataError(source, line, column, "empty cell in column '" + column_name + "'");
  }
  double value = 0.0;
  switch (ParseNumber(cell, &value)) {
    case NumberParse::kOk:
      return value;
    case NumberParse::kOutOfRange:
      ThrowDataError(source, line, column, "'" + cell + "' is out of the range of a double");
    case NumberParse::kNotFinite:
      ThrowDataError(source, line, column, "'" + cell + "' is not a finite number");
    case NumberParse::kNotANumber:
      break;
  }
  ThrowDataError(source, line, column, "'" + cell + "' is not a number");
}

std::string ListLines(const std::vector<int>& lines) {
  std::ostringstream text;
  const std::size_t shown = std::min<std::size_t>(lines.size(), 10);
  for (std::size_t i = 0; i < shown; ++i) text << (i ? ", " : "") << lines[i];
  if (lines.size() > shown) text << ", ...";
  return text.str();
}

}  // namespace

Measurements ParseMeasurementsCsv(const std::string& text, const std::string& source,
                                  const Drive& drive, std::vector<std::string>* warnings) {
  drive.Validate();
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  std::vector<int> row_lines;
  int header_line = 0;

  for (const CsvLine& csv_line : SplitCsvText(text)) {
    const int line_number = csv_line.line;
    const std::vector<std::string>& cells = csv_line.cells;
    if (header.empty()) {
      header_line = line_number;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].empty()) {
          ThrowDataError(source, line_number, c + 1, "empty column name in header");
        }
        double ignored = 0.0;
        if (ParseNumber(cells[c], &ignored) == NumberParse::kOk) {
          ThrowDataError(
              source, line_number, c + 1,
              "expected a header line naming the columns, found the number '" + cells[c] + "'");
        }
        for (std::size_t earlier = 0; earlier < c; ++earlier) {
          if (cells[earlier] == cells[c]) {
            ThrowDataError(source, line_number, c + 1,
                           "duplicate column '" + cells[c] + "' (also column " +
                               std::to_string(earlier + 1) + ")");
          }
        }
      }
      header = cells;
      columns.assign(header.size(), {});
      continue;
    }
    if (cells.size() != header.size()) {
      ThrowDataError(source, line_number, 0,
                     "row has " + std::to_string(cells.size()) + " cells, the header has " +
                         std::to_string(header.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      columns[c].push_back(ParseCell(cells[c], source, line_number, c + 1, header[c]));
    }
    row_lines.push_back(line_number);
  }
  if (text.empty()) ThrowDataError(source, 0, 0, "file is empty");
  if (header.empty()) ThrowDataError(source, 0, 0, "no header line (the file holds only comments)");

  auto find_column = [&](const std::string& name) -> int {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return static_cast<int>(c);
    }
    return -1;
  };
  const int speed_column = find_column("speed");
  const int torque_column = find_column("torque");
  const int current_column = find_column("current");
  auto header_list = [&] {
    std::string names;
    for (const auto& name : header) names += (names.empty() ? "" : ", ") + name;
    return names;
  };
  if (speed_column < 0) {
    ThrowDataError(source, header_line, 0,
                   "missing required column 'speed' (the header has: " + header_list() + ")");
  }
  if (torque_column < 0 && current_column < 0) {
    ThrowDataError(source, header_line, 0,
                   "missing required column: one of 'torque' or 'current' (the header has: " +
                       header_list() + ")");
  }
  if (row_lines.empty()) ThrowDataError(source, header_line, 0, "header but no data rows");
  if (torque_column >= 0 && current_column >= 0 && warnings) {
    warnings->push_back(source + ": both 'torque' and 'current' are present; using 'torque'");
  }

  Measurements data;
  data.source = source;
  std::vector<int> zero_speed_lines;
  for (std::size_t r = 0; r < row_lines.size(); ++r) {
    const double speed = columns[speed_column][r];
    if (speed == 0.0) {
      zero_speed_lines.push_back(row_lines[r]);
      continue;
    }
    data.speed.push_back(speed);
    data.torque.push_back(torque_column >= 0
                              ? columns[torque_column][r]
                              : drive.TorquePerAmpere() * columns[current_column][r]);
    data.line.push_back(row_lines[r]);
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (static_cast<int>(c) == speed_column || static_cast<int>(c) == torque_column) continue;
      data.signals[header[c]].push_back(columns[c][r]);
    }
  }
  if (!zero_speed_lines.empty() && warnings) {
    warnings->push_back(source + ": dropped " + std::to_string(zero_speed_lines.size()) +
                        " row(s) with zero speed, where friction is not defined by a steady "
                        "speed (line " +
                        ListLines(zero_speed_lines) + ")");
  }
  if (data.size() == 0) ThrowDataError(source, 0, 0, "no rows with non-zero speed");
  return data;
}

Measurements ReadMeasurementsCsv(const std::string& path, const Drive& drive,
                                 std::vector<std::string>* warnings) {
  return ParseMeasurementsCsv(ReadTextFile(path), path, drive, warnings);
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
