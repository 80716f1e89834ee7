#pragma once

#include <string_view>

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

}  // namespace frictune
