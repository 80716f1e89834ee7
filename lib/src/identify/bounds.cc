#include "frictune/identify/bounds.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "frictune/data/parse_number.h"

namespace frictune {
namespace {

bool IsMagnitude(int i) {
  return i == StribeckParameters::kFcPos || i == StribeckParameters::kFsPos ||
         i == StribeckParameters::kFcNeg || i == StribeckParameters::kFsNeg;
}

double ParseBound(const std::string& text, const std::string& assignment) {
  double value = 0.0;
  if (ParseNumber(text, &value) != NumberParse::kOk) {
    throw std::invalid_argument("bound '" + assignment + "': '" + text +
                                "' is not a finite number");
  }
  return value;
}

}  // namespace

void StribeckBounds::Validate() const {
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const std::string& name = StribeckParameters::Names()[i];
    std::ostringstream message;
    if (!(std::isfinite(lower[i]) && std::isfinite(upper[i]) && lower[i] < upper[i])) {
      message << "bounds of " << name << " must be finite with lower < upper, while ["
              << lower[i] << ", " << upper[i] << "] was given";
      throw std::invalid_argument(message.str());
    }
    if (StribeckParameters::IsStribeckSpeed(i) && !(lower[i] > 0.0)) {
      message << "lower bound of " << name << " must be > 0 (a Stribeck speed), while "
              << lower[i] << " was given";
      throw std::invalid_argument(message.str());
    }
    if (IsMagnitude(i) && lower[i] < 0.0) {
      message << "lower bound of " << name << " must be >= 0 (a torque magnitude), while "
              << lower[i] << " was given";
      throw std::invalid_argument(message.str());
    }
  }
}

bool StribeckBounds::Contains(const StribeckParameters& p) const {
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    if (!(p[i] >= lower[i] && p[i] <= upper[i])) return false;
  }
  return true;
}

void StribeckBounds::Apply(const std::string& assignment) {
  const auto equals = assignment.find('=');
  const auto colon = assignment.find(':', equals == std::string::npos ? 0 : equals);
  if (equals == std::string::npos || colon == std::string::npos) {
    throw std::invalid_argument("bound '" + assignment +
                                "' is not of the form NAME=LOWER:UPPER, e.g. vs_pos=0.01:2");
  }
  const int i = StribeckParameters::IndexOf(assignment.substr(0, equals));
  lower[i] = ParseBound(assignment.substr(equals + 1, colon - equals - 1), assignment);
  upper[i] = ParseBound(assignment.substr(colon + 1), assignment);
}

StribeckBounds DefaultStribeckBounds(const Measurements& data) {
  const double tau = data.MaxAbsTorque() > 0.0 ? data.MaxAbsTorque() : 1.0;
  const double v_max = data.MaxAbsSpeed();
  const double v_min = data.MinAbsSpeed();
  StribeckBounds bounds;
  for (int b : {0, 4}) {
    bounds.lower[b + 0] = 0.0;
    bounds.upper[b + 0] = 2.0 * tau;
    bounds.lower[b + 1] = 0.0;
    bounds.upper[b + 1] = 2.0 * tau;
    bounds.lower[b + 2] = v_min / 10.0;
    bounds.upper[b + 2] = 2.0 * v_max;
    bounds.lower[b + 3] = 0.0;
    bounds.upper[b + 3] = 2.0 * tau / v_max;
  }
  return bounds;
}

}  // namespace frictune
