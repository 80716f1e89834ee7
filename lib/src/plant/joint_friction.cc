#include "frictune/plant/joint_friction.h"

#include <algorithm>
#include <string>

#include "frictune/validation.h"

namespace frictune {

double JointFriction::StictionSlope() const {
  if (!enabled) return 0.0;
  return std::max(std::abs(Torque(zero_speed_band)), std::abs(Torque(-zero_speed_band))) /
         zero_speed_band;
}

void JointFriction::Validate() const {
  RequireAbove("friction.zero_speed_band", zero_speed_band, 0.0);
  if (!enabled) return;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const std::string name = "friction." + StribeckParameters::Names()[i];
    if (StribeckParameters::IsStribeckSpeed(i)) {
      RequireAbove(name, parameters[i], 0.0);
    } else if (i == StribeckParameters::kSigmaPos || i == StribeckParameters::kSigmaNeg) {
      RequireFinite(name, parameters[i]);
    } else {
      RequireAtLeast(name, parameters[i], 0.0);
    }
  }
}

}  // namespace frictune
