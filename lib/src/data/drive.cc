#include "frictune/data/drive.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace frictune {
namespace {

void RequirePositive(const char* name, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream message;
    message << name << " must be a finite number > 0, while " << value << " was given";
    throw std::invalid_argument(message.str());
  }
}

}  // namespace

void Drive::Validate() const {
  RequirePositive("gear ratio i1", gear_ratio);
  RequirePositive("efficiency eta1", efficiency);
  if (efficiency > 1.0) {
    std::ostringstream message;
    message << "efficiency eta1 must be in (0, 1], while " << efficiency << " was given";
    throw std::invalid_argument(message.str());
  }
  RequirePositive("torque constant kT", torque_constant);
}

}  // namespace frictune
