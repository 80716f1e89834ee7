#include "frictune/data/drive.h"

#include "frictune/validation.h"

namespace frictune {

void Drive::Validate() const {
  RequireAbove("drive.gear_ratio (i1)", gear_ratio, 0.0);
  RequireAboveAtMost("drive.efficiency (eta1)", efficiency, 0.0, 1.0);
  RequireAbove("drive.torque_constant (kT)", torque_constant, 0.0);
}

}  // namespace frictune
