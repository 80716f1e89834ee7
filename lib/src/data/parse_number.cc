#include "frictune/data/parse_number.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace frictune {

NumberParse ParseNumber(std::string_view text, double* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') {
    ++begin;  // from_chars does not take a leading '+'; nor is "+-1" a number
    if (begin != end && *begin == '-') return NumberParse::kNotANumber;
  }
  double parsed = 0.0;
  const auto [rest, error] = std::from_chars(begin, end, parsed);
  if (error == std::errc::result_out_of_range) return NumberParse::kOutOfRange;
  if (begin == end || error != std::errc() || rest != end) return NumberParse::kNotANumber;
  if (!std::isfinite(parsed)) return NumberParse::kNotFinite;
  *value = parsed;
  return NumberParse::kOk;
}

std::optional<std::uint64_t> ParseWholeNumber(std::string_view text, std::uint64_t minimum,
                                              std::uint64_t maximum) {
  const char* end = text.data() + text.size();
  std::uint64_t value = 0;
  const auto [rest, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || rest != end || value < minimum || value > maximum) {
    return std::nullopt;
  }
  return value;
}

std::vector<std::string> SplitText(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, separator)) parts.push_back(part);
  return parts;
}

std::string JoinText(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? separator : "") + items[i];
  return text;
}

}  // namespace frictune
