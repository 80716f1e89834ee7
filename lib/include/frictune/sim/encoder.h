#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace frictune {

// How the controller sees the joint. "exact": the true angle and speed. "encoder": the
// angle quantised to the encoder's resolution with Gaussian noise added, and the speed
// differentiated from consecutive samples and low-pass filtered, as on a drive without
// a tachometer.
struct SensorSettings {
  std::string kind = "exact";            // exact | encoder
  double resolution = 1.5e-4;            // angle per count at the joint [rad], >= 0 (0: none)
  double noise_sd = 0.0;                 // angle noise [rad], >= 0
  double speed_filter_time_constant = 0.005;  // first-order filter on the speed [s], >= 0

  // Throws std::invalid_argument naming the first bad value (keys "sensor.*").
  void Validate() const;
};

// Input: true angle [rad] and speed [rad/s] at a sample. Output: measured angle [rad] and
// speed [rad/s]. State: previous measured angle, filtered speed, noise generator.
class Encoder {
 public:
  Encoder(const SensorSettings& settings, double sample_time_s, std::uint64_t seed);

  struct Reading {
    double angle, speed;
  };
  Reading Read(double angle, double speed);

 private:
  SensorSettings settings_;
  double sample_time_s_;
  std::mt19937_64 generator_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  bool first_ = true;
  double previous_angle_ = 0.0;
  double filtered_speed_ = 0.0;
};

}  // namespace frictune
