#pragma once

#include <string>

namespace frictune {

// Checks of user-supplied settings. Each throws std::invalid_argument with the setting's
// name and the value seen, e.g. "plant.arm_mass must be >= 0, while -1 was given".
void RequireFinite(const std::string& name, double value);
void RequireAtLeast(const std::string& name, double value, double minimum);
void RequireAbove(const std::string& name, double value, double minimum);
void RequireInRange(const std::string& name, double value, double minimum, double maximum);
// minimum < value < maximum.
void RequireBetween(const std::string& name, double value, double minimum, double maximum);
// minimum < value <= maximum.
void RequireAboveAtMost(const std::string& name, double value, double minimum, double maximum);

}  // namespace frictune
