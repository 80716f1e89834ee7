#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace frictune {

// The unknown disturbance torque D(t) of eq. (2). The controller never sees it. Each
// component is switched on by `kind`: none, step, sinusoid, noise, or sum (all three).
struct DisturbanceParameters {
  std::string kind = "none";    // none | step | sinusoid | noise | sum
  double step_torque = 2.0;     // height of the step [N*m], any finite value
  double step_time = 5.0;       // time of the step [s], >= 0
  double sine_amplitude = 1.0;  // [N*m], >= 0
  double sine_frequency = 0.5;  // [Hz], >= 0
  double noise_sd = 0.5;        // standard deviation of the noise [N*m], >= 0
  double noise_bandwidth = 5.0; // highest frequency in the noise [Hz], > 0
};

// Band-limited noise is a sum of 32 cosines of equal amplitude, random phase and
// frequency uniform in (0, bandwidth]: smooth in t (the RK4 substeps see a continuous
// function), limited to the band, with the requested standard deviation, and the same
// for a seed.
class Disturbance {
 public:
  // Throws std::invalid_argument naming the first bad value.
  Disturbance(const DisturbanceParameters& parameters, std::uint64_t seed);

  // D(t) [N*m].
  double Torque(double time) const;

  static const std::vector<std::string>& Kinds();

 private:
  struct Cosine {
    double amplitude, angular_frequency, phase;
  };
  DisturbanceParameters parameters_;
  bool step_ = false, sinusoid_ = false;
  std::vector<Cosine> noise_;
};

}  // namespace frictune
