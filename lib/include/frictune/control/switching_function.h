#pragma once

#include <string>

namespace frictune {

// The discontinuous term of a sliding-mode law: sgn(s), or the paper's sat(s) of
// section 4 with boundary layer Delta: s/Delta inside |s| <= Delta, sgn(s) outside.
struct SwitchingFunction {
  enum class Kind { kSign, kSaturation };
  Kind kind = Kind::kSaturation;
  double boundary_layer = 0.05;  // Delta [same unit as s], > 0 (used by sat only)

  double operator()(double s) const;

  // "sat" or "sgn" -> kind; throws std::invalid_argument naming `key` otherwise.
  static Kind KindFromName(const std::string& key, const std::string& name);
  // Throws std::invalid_argument naming `key` for a boundary layer that is not > 0.
  void Validate(const std::string& key) const;
};

// The switching term (U + eta) sw(s) of the classic laws, eqs. (7) and (8), with a fixed
// bound U chosen a priori (the ANFTSM adapts its bound instead, eq. (14)).
struct FixedSwitching {
  double gain = 5.0;            // U, bound on the uncertainty [rad/s^2], >= 0
  double eta = 0.1;             // switching margin [rad/s^2], > 0
  SwitchingFunction function;   // sat with Delta, or sgn

  double operator()(double s) const { return (gain + eta) * function(s); }
  // Throws std::invalid_argument naming `key`.switching_gain, .eta or .boundary_layer.
  void Validate(const std::string& key) const;
};

// sgn(x) |x|^power, the guarded fractional power used by every terminal surface: the
// base is never negative and 0^power is 0 for power > 0.
double SignedPower(double x, double power);

}  // namespace frictune
