#include "frictune/friction/effects/temperature.h"

#include <algorithm>
#include <charconv>

namespace frictune::effects {

std::string Temperature::AbsoluteZeroText() {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, kAbsoluteZero).ptr;
  return std::string(text, end);
}

EffectInfo Temperature::Info() {
  return {EffectKind::kTemperature, "temperature",
          "Fc + kc_temp (T - T0) and sigma + kv_temp (T - T0), both branches",
          "the lubricant's viscosity falls as the gearbox warms, so the viscous and Coulomb "
          "friction change with temperature",
          {"temperature"}, "reference=T0 [degC] (default: the data's mean temperature)",
          "Bittencourt, Wernholt, Sander-Tavallaey and Brogardh, IEEE/RSJ IROS 2010 (an "
          "extended friction model with load and temperature effects in robot joints); Simoni, "
          "Beschi, Legnani and Visioli, Robotica 35(12), 2017 (temperature in joint friction)"};
}

std::vector<ParameterSpec> Temperature::Parameters(const Effect&, const DataScale& scale) {
  const double span = std::max(scale.temperature_span, 1.0);
  ParameterSpec coulomb{"kc_temp", "N*m/degC", "Coulomb torque per degree"};
  coulomb.lower = -2.0 * scale.torque / span;
  coulomb.upper = -coulomb.lower;
  coulomb.initial = 0.0;
  coulomb.needs_variation_of = "temperature";
  ParameterSpec viscous{"kv_temp", "N*m*s/(rad*degC)", "viscous coefficient per degree"};
  viscous.lower = -2.0 * scale.torque / (scale.max_speed * span);
  viscous.upper = -viscous.lower;
  viscous.initial = 0.0;
  viscous.needs_variation_of = "temperature";
  return {coulomb, viscous};
}

}  // namespace frictune::effects
