#include "frictune/friction/effects/lugre.h"

namespace frictune::effects {

EffectInfo Lugre::Info() {
  return {EffectKind::kLugre, "lugre",
          "dz/dt = v - sigma0 |v| z / g(v), T_f = sigma0 z + sigma1 dz/dt + sigma v",
          "the contact behaves as elastic bristles: a spring before sliding (presliding) and "
          "hysteresis at speed reversals",
          {"time"}, "",
          "Canudas de Wit, Olsson, Astrom and Lischinsky, IEEE Transactions on Automatic "
          "Control 40(3), 1995"};
}

std::vector<ParameterSpec> Lugre::Parameters(const Effect&, const DataScale& scale) {
  // Presliding deflections of joints lie between about 1e-5 and 1e-2 rad, so the
  // stiffness g / z spans those decades of tau per radian.
  ParameterSpec stiffness{"sigma0", "N*m/rad", "bristle stiffness", ParameterGroup::kShared,
                          SearchScale::kLog, false};
  stiffness.minimum = 0.0;
  stiffness.lower = 10.0 * scale.torque;
  stiffness.upper = 1e5 * scale.torque;
  stiffness.needs_variation_of = "time";
  ParameterSpec damping{"sigma1", "N*m*s/rad", "bristle damping", ParameterGroup::kShared,
                        SearchScale::kLinear, false};
  damping.minimum = 0.0;
  damping.may_be_zero = true;  // an undamped bristle is a physical limit, not a failed fit
  damping.upper = 100.0 * scale.torque / scale.max_speed;
  damping.needs_variation_of = "time";
  return {stiffness, damping};
}

}  // namespace frictune::effects
