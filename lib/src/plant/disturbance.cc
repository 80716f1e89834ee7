#include "frictune/plant/disturbance.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {
namespace {

constexpr int kNoiseCosines = 32;
constexpr double kTwoPi = 6.283185307179586;

}  // namespace

const std::vector<std::string>& Disturbance::Kinds() {
  static const std::vector<std::string> kinds = {"none", "step", "sinusoid", "noise", "sum"};
  return kinds;
}

Disturbance::Disturbance(const DisturbanceParameters& parameters, std::uint64_t seed)
    : parameters_(parameters) {
  const auto& kinds = Kinds();
  if (std::find(kinds.begin(), kinds.end(), parameters.kind) == kinds.end()) {
    throw std::invalid_argument("disturbance.kind must be one of none, step, sinusoid, noise, "
                                "sum, while '" + parameters.kind + "' was given");
  }
  RequireFinite("disturbance.step_torque", parameters.step_torque);
  RequireAtLeast("disturbance.step_time", parameters.step_time, 0.0);
  RequireAtLeast("disturbance.sine_amplitude", parameters.sine_amplitude, 0.0);
  RequireAtLeast("disturbance.sine_frequency", parameters.sine_frequency, 0.0);
  RequireAtLeast("disturbance.noise_sd", parameters.noise_sd, 0.0);
  RequireAbove("disturbance.noise_bandwidth", parameters.noise_bandwidth, 0.0);

  const bool sum = parameters.kind == "sum";
  step_ = sum || parameters.kind == "step";
  sinusoid_ = sum || parameters.kind == "sinusoid";
  if (sum || parameters.kind == "noise") {
    // Equal amplitudes a with sum a^2/2 = sd^2 give the requested variance.
    const double amplitude = parameters.noise_sd * std::sqrt(2.0 / kNoiseCosines);
    std::mt19937_64 generator(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < kNoiseCosines; ++i) {
      const double frequency = parameters.noise_bandwidth * (1.0 - unit(generator));
      noise_.push_back({amplitude, kTwoPi * frequency, kTwoPi * unit(generator)});
    }
  }
}

double Disturbance::Torque(double time) const {
  double torque = 0.0;
  if (step_ && time >= parameters_.step_time) torque += parameters_.step_torque;
  if (sinusoid_) {
    torque += parameters_.sine_amplitude * std::sin(kTwoPi * parameters_.sine_frequency * time);
  }
  for (const Cosine& cosine : noise_) {
    torque += cosine.amplitude * std::cos(cosine.angular_frequency * time + cosine.phase);
  }
  return torque;
}

}  // namespace frictune
