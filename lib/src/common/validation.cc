#include "frictune/validation.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace frictune {
namespace {

[[noreturn]] void Reject(const std::string& name, const std::string& requirement, double value) {
  // The value as typed, in the fewest digits that give it back: 1.0000001, not 1.
  char digits[32];
  char* end = std::to_chars(digits, digits + sizeof digits, value).ptr;
  throw std::invalid_argument(name + " must be " + requirement + ", while " +
                              std::string(digits, static_cast<std::size_t>(end - digits)) + " was given");
}

std::string Bound(const char* relation, double bound) {
  std::ostringstream text;
  text << relation << ' ' << bound;
  return text.str();
}

}  // namespace

void RequireFinite(const std::string& name, double value) {
  if (!std::isfinite(value)) Reject(name, "a finite number", value);
}

void RequireAtLeast(const std::string& name, double value, double minimum) {
  if (!(std::isfinite(value) && value >= minimum)) Reject(name, Bound(">=", minimum), value);
}

void RequireAbove(const std::string& name, double value, double minimum) {
  if (!(std::isfinite(value) && value > minimum)) Reject(name, Bound(">", minimum), value);
}

void RequireBetween(const std::string& name, double value, double minimum, double maximum) {
  if (!(std::isfinite(value) && value > minimum && value < maximum)) {
    std::ostringstream range;
    range << "in (" << minimum << ", " << maximum << ")";
    Reject(name, range.str(), value);
  }
}

void RequireAboveAtMost(const std::string& name, double value, double minimum, double maximum) {
  if (!(std::isfinite(value) && value > minimum && value <= maximum)) {
    std::ostringstream range;
    range << "in (" << minimum << ", " << maximum << "]";
    Reject(name, range.str(), value);
  }
}

void RequireInRange(const std::string& name, double value, double minimum, double maximum) {
  if (!(std::isfinite(value) && value >= minimum && value <= maximum)) {
    std::ostringstream range;
    range << "in [" << minimum << ", " << maximum << "]";
    Reject(name, range.str(), value);
  }
}

}  // namespace frictune
