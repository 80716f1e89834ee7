#include "frictune/data/csv_text.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "frictune/data/csv_reader.h"

namespace frictune {
namespace {

std::string Trim(const std::string& text) {
  const char* blanks = " \t\r";
  const auto first = text.find_first_not_of(blanks);
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

std::vector<CsvLine> SplitCsvText(const std::string& text) {
  std::istringstream stream(text);
  std::string raw;
  int line_number = 0;
  std::vector<CsvLine> lines;
  while (std::getline(stream, raw)) {
    ++line_number;
    if (line_number == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);
    const std::string line = Trim(raw);
    if (line.empty() || line[0] == '#') continue;
    lines.push_back({line_number, SplitCells(line)});
  }
  return lines;
}

std::string ReadTextFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    ThrowDataError(path, 0, 0, "is a directory, not a file");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    ThrowDataError(path, 0, 0, std::string("cannot open file (") + std::strerror(errno) + ")");
  }
  // Sized once: a million-row file is read without regrowing the string.
  std::string text;
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  if (size > 0) {
    text.resize(static_cast<std::size_t>(size));
    file.seekg(0);
    file.read(text.data(), size);
  }
  if (file.bad()) ThrowDataError(path, 0, 0, "read error");
  return text;
}

void ThrowDataError(const std::string& source, int line, int column, const std::string& message) {
  std::ostringstream text;
  text << source;
  if (line > 0) text << ':' << line;
  if (column > 0) text << ':' << column;
  text << ": " << message;
  throw DataError(text.str());
}

}  // namespace frictune
