#include "frictune/validation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace frictune {
namespace {

[[noreturn]] void Reject(const std::string& name, const std::string& requirement, double value) {
  std::ostringstream message;
  message << name << " must be " << requirement << ", while " << value << " was given";
  throw std::invalid_argument(message.str());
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

void RequireInRange(const std::string& name, double value, double minimum, double maximum) {
  if (!(std::isfinite(value) && value >= minimum && value <= maximum)) {
    std::ostringstream range;
    range << "in [" << minimum << ", " << maximum << "]";
    Reject(name, range.str(), value);
  }
}

}  // namespace frictune
