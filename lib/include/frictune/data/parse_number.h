#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace frictune {

// What ParseNumber made of a text.
enum class NumberParse {
  kOk,          // a finite double, the whole text consumed
  kNotANumber,  // empty, trailing characters, or no number at all
  kOutOfRange,  // a number too large (or too small) for a double
  kNotFinite,   // "nan", "inf" and their kin
};

// Parses the whole of `text` as a decimal double, allowing a leading '+'. The value is
// written only on kOk. Locale-independent (std::from_chars).
NumberParse ParseNumber(std::string_view text, double* value);

// The whole of `text` as a whole number in [minimum, maximum], or nullopt: decimal digits
// only (no sign, point, exponent or space), for counts, indices and seeds.
std::optional<std::uint64_t> ParseWholeNumber(std::string_view text, std::uint64_t minimum,
                                              std::uint64_t maximum);

// The items of a list such as "a,b,,c" split at `separator`, empty ones kept (a trailing
// separator adds none), for parsers of command-line lists.
std::vector<std::string> SplitText(const std::string& text, char separator);

// The other way: `items` with `separator` between them, JoinText({"ga", "ceres"}, ", ") is
// "ga, ceres", for lists in messages and defaults.
std::string JoinText(const std::vector<std::string>& items, const std::string& separator);

}  // namespace frictune
