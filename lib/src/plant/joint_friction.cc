#include "frictune/plant/joint_friction.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "frictune/validation.h"

namespace frictune {

FrictionSample JointFriction::Sample(double angle, double speed) const {
  FrictionSample sample;
  sample.speed = speed;
  sample.position = angle;
  sample.temperature = temperature;
  sample.load = load;
  sample.acceleration = 0.0;  // the inertia effect is the plant's inertia
  return sample;
}

double JointFriction::Torque(double angle, double speed, const FrictionState<double>* state) const {
  if (!enabled) return 0.0;
  const FrictionModel& m = model.model;
  const double* p = model.params.data();
  if (m.IsDynamic() && state && state->started) {
    // Held within the step: evaluated at the state's own time.
    FrictionState<double> held = *state;
    FrictionSample sample = Sample(angle, speed);
    sample.time = state->time;
    return m.Torque(p, sample, &held);
  }
  if (std::abs(speed) >= zero_speed_band) return m.Torque(p, Sample(angle, speed));
  return m.Torque(p, Sample(angle, std::copysign(zero_speed_band, speed))) *
         (std::abs(speed) / zero_speed_band);
}

void JointFriction::Advance(double time, double angle, double speed,
                            FrictionState<double>* state) const {
  if (!enabled || !model.model.IsDynamic()) return;
  FrictionSample sample = Sample(angle, speed);
  sample.time = time;
  model.model.Torque(model.params.data(), sample, state);
}

double JointFriction::Inertia() const {
  const int offset = model.model.OffsetOf(EffectKind::kInertia);
  return enabled && offset >= 0 ? model.params[offset] : 0.0;
}

double JointFriction::StictionSlope() const {
  if (!enabled) return 0.0;
  double largest = 0.0;
  const int ripple = model.model.OffsetOf(EffectKind::kPositionRipple);
  const double period = ripple >= 0 ? model.params[ripple] : 0.0;
  for (int k = 0; k < (ripple >= 0 ? 16 : 1); ++k) {
    const double angle = period * k / 16.0;
    for (double v : {zero_speed_band, -zero_speed_band}) {
      largest = std::max(largest, std::abs(model.model.Torque(model.params.data(), Sample(angle, v))));
    }
  }
  return largest / zero_speed_band;
}

void JointFriction::Validate() const {
  RequireAbove("friction.zero_speed_band", zero_speed_band, 0.0);
  RequireFinite("friction.temperature", temperature);
  RequireAtLeast("friction load (the payload)", load, 0.0);
  if (!enabled) return;
  const ParameterLayout layout = model.model.Layout(DataScale{});
  if (static_cast<int>(model.params.size()) != layout.size()) {
    throw std::invalid_argument("the friction model " + model.model.Description() + " has " +
                                std::to_string(layout.size()) + " parameters, while " +
                                std::to_string(model.params.size()) + " were given");
  }
  for (int i = 0; i < layout.size(); ++i) {
    const std::string name = "friction." + layout[i].name;
    if (layout[i].scale == SearchScale::kLog) {
      RequireAbove(name, model.params[i], 0.0);
    } else if (layout[i].minimum > -1e300) {
      RequireAtLeast(name, model.params[i], layout[i].minimum);
    } else {
      RequireFinite(name, model.params[i]);
    }
  }
}

}  // namespace frictune
