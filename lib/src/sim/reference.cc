#include "frictune/sim/reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {

const std::vector<std::string>& ReferenceSettings::Kinds() {
  static const std::vector<std::string> kinds = {"sinusoid", "step", "point-to-point"};
  return kinds;
}

void ReferenceSettings::Validate() const {
  const auto& kinds = Kinds();
  if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
    throw std::invalid_argument("reference.kind must be one of sinusoid, step, point-to-point, "
                                "while '" + kind + "' was given");
  }
  RequireFinite("reference.amplitude", amplitude);
  RequireAtLeast("reference.angular_frequency", angular_frequency, 0.0);
  RequireFinite("reference.offset", offset);
  RequireAtLeast("reference.start_time", start_time, 0.0);
  RequireAbove("reference.move_time", move_time, 0.0);
}

ReferenceSample ReferenceSettings::At(double time) const {
  ReferenceSample sample;
  sample.angle = offset;
  if (kind == "sinusoid") {
    const double w = angular_frequency;
    sample.angle += amplitude * std::sin(w * time);
    sample.speed = amplitude * w * std::cos(w * time);
    sample.acceleration = -amplitude * w * w * std::sin(w * time);
  } else if (kind == "step") {
    if (time >= start_time) sample.angle += amplitude;
  } else {
    // Quintic 10 r^3 - 15 r^4 + 6 r^5 of r = (t - start) / move_time.
    const double r = std::clamp((time - start_time) / move_time, 0.0, 1.0);
    const double r2 = r * r;
    sample.angle += amplitude * r2 * r * (10.0 - 15.0 * r + 6.0 * r2);
    sample.speed = amplitude / move_time * 30.0 * r2 * (1.0 - 2.0 * r + r2);
    sample.acceleration = amplitude / (move_time * move_time) * 60.0 * r * (1.0 - 3.0 * r + 2.0 * r2);
  }
  return sample;
}

}  // namespace frictune
