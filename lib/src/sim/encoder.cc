#include "frictune/sim/encoder.h"

#include <cmath>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {

void SensorSettings::Validate() const {
  if (kind != "exact" && kind != "encoder") {
    throw std::invalid_argument("sensor.kind must be exact or encoder, while '" + kind +
                                "' was given");
  }
  RequireAtLeast("sensor.resolution", resolution, 0.0);
  RequireAtLeast("sensor.noise_sd", noise_sd, 0.0);
  RequireAtLeast("sensor.speed_filter_time_constant", speed_filter_time_constant, 0.0);
}

Encoder::Encoder(const SensorSettings& settings, double sample_time_s, std::uint64_t seed)
    : settings_(settings), sample_time_s_(sample_time_s), generator_(seed) {
  settings.Validate();
  RequireAbove("control.sample_time", sample_time_s, 0.0);
}

Encoder::Reading Encoder::Read(double angle, double speed) {
  if (settings_.kind == "exact") return {angle, speed};
  double measured = angle + settings_.noise_sd * noise_(generator_);
  if (settings_.resolution > 0.0) {
    measured = settings_.resolution * std::floor(measured / settings_.resolution);
  }
  if (first_) {
    // The drive starts at rest on a known angle; differentiating needs one sample.
    first_ = false;
    previous_angle_ = measured;
    filtered_speed_ = 0.0;
    return {measured, filtered_speed_};
  }
  const double raw_speed = (measured - previous_angle_) / sample_time_s_;
  previous_angle_ = measured;
  // Exact discretisation of the first-order filter T y' + y = u over one period.
  const double tau = settings_.speed_filter_time_constant;
  const double keep = tau > 0.0 ? std::exp(-sample_time_s_ / tau) : 0.0;
  filtered_speed_ = keep * filtered_speed_ + (1.0 - keep) * raw_speed;
  return {measured, filtered_speed_};
}

}  // namespace frictune
