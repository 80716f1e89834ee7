#include "frictune/control/switching_function.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {

double SwitchingFunction::operator()(double s) const {
  if (kind == Kind::kSign) return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
  return std::clamp(s / boundary_layer, -1.0, 1.0);
}

SwitchingFunction::Kind SwitchingFunction::KindFromName(const std::string& key,
                                                        const std::string& name) {
  if (name == "sat") return Kind::kSaturation;
  if (name == "sgn") return Kind::kSign;
  throw std::invalid_argument(key + " must be sat or sgn, while '" + name + "' was given");
}

void SwitchingFunction::Validate(const std::string& key) const {
  RequireAbove(key + ".boundary_layer", boundary_layer, 0.0);
}

void FixedSwitching::Validate(const std::string& key) const {
  RequireAtLeast(key + ".switching_gain", gain, 0.0);
  RequireAbove(key + ".eta", eta, 0.0);
  function.Validate(key);
}

double SignedPower(double x, double power) {
  if (x == 0.0) return 0.0;
  return std::copysign(std::pow(std::abs(x), power), x);
}

}  // namespace frictune
