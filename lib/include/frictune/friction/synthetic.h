#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/friction/model_json.h"

namespace frictune {

// How a synthetic joint moves and what its log records.
struct SyntheticMotion {
  enum class Kind {
    kSweep,      // constant-speed runs, each speed held for samples_per_speed samples
    kSinusoid,   // v(t) = peak_speed sin(2 pi frequency t)
    kSegments,   // the sweep's speeds in turn, joined by linear ramps of ramp_time
    kReversals,  // a slow triangle wave in speed between -peak_speed and +peak_speed
  };
  Kind kind = Kind::kSweep;
  std::vector<double> speeds;     // kSweep, kSegments [rad/s], none zero
  int samples_per_speed = 1;      // kSweep, kSegments, >= 1
  double sample_time = 1e-3;      // between samples [s], > 0
  double duration = 10.0;         // kSinusoid, kReversals [s], > 0
  double peak_speed = 1.0;        // kSinusoid, kReversals [rad/s], > 0
  double frequency = 0.5;         // kSinusoid, kReversals [Hz], > 0
  double ramp_time = 0.05;        // kSegments [s], >= 0
  double start_position = 0.0;    // [rad]
  // A temperature that rises linearly from the first sample to the last [degC].
  double temperature_start = 25.0, temperature_end = 25.0;
  // Payloads [kg]: the whole motion is repeated once per payload, in order.
  std::vector<double> loads = {0.0};
  // Passes of the motion at each payload, >= 1: with a temperature ramp, several passes
  // show every speed at several temperatures, so temperature is not tied to speed.
  int repeats = 1;
  // Columns written beside speed and torque: any of time, position, temperature, load,
  // acceleration. The columns the model's effects need are always written.
  std::vector<std::string> columns;
};

// Synthetic measurements of `truth` along `motion`: torque = the model's friction at each
// sample (LuGre's state carried along the samples) plus N(0, noise_sd^2), seeded. Rows
// with zero speed are left out, as the CSV reader drops them. Throws
// std::invalid_argument naming a bad motion setting or column.
Measurements GenerateMeasurements(const ParameterizedModel& truth, const SyntheticMotion& motion,
                                  double noise_sd, std::uint64_t seed);

// Throws std::invalid_argument naming a column GenerateMeasurements cannot write.
void CheckSyntheticColumns(const std::vector<std::string>& columns);

// "sweep", "sinusoid", "segments", "reversals" and back; throws std::invalid_argument.
SyntheticMotion::Kind ParseMotionKind(const std::string& name);

// The sizes of a motion that the default effect sizes below scale to.
struct MotionSizes {
  double max_speed = 0.0;          // v_max [rad/s]
  double position_span = 0.0;      // X [rad]
  double max_acceleration = 0.0;   // a_max [rad/s^2]
  double max_load = 0.0;           // m_max [kg]
  double mean_temperature = 25.0;  // (T_start + T_end) / 2 [degC]
};
// The sizes of a whole motion (every payload's pass). Throws as GenerateMeasurements for
// a bad motion.
MotionSizes SizesOf(const SyntheticMotion& motion);

// The model `base` (which may carry effects already) with `effects` added, each effect's
// parameters set to a size a real drive would show, scaled to the base parameters of the
// branch (Fc, Fs, sigma; the mean of both branches for a shared parameter, written with a
// bar) and to the motion (peak speed v_max, position span X, peak acceleration a_max,
// mean temperature, largest payload m_max):
//   stribeck-exponent  delta = 1 on both branches (Armstrong-Helouvry et al. report 0.5
//                      to 2; the paper's 2 would hide the effect);
//   quadratic-viscous  cq = 0.1 (Fc + sigma v_max) / v_max^2: at the peak speed the drag
//                      adds a tenth of the branch's friction (no default when v_max = 0);
//   position-ripple    P = X / 10 (ten periods along the log; 2 pi / 50 when the motion
//                      does not move), a_k = 0.05 Fc_bar / k and b_k = 0.03 Fc_bar / k:
//                      a ripple of about 6 % of the Coulomb torque, falling with k;
//   temperature        T0 = the mean temperature unless the effect names its reference,
//                      kc_temp = -0.002 Fc_bar and kv_temp = -0.01 sigma_bar per degC: the
//                      viscous term falls by 1 % per degree as the oil thins;
//   load-dependent     kc_load = 0.3 Fc_bar / m and ks_load = 0.3 Fs_bar / m per kg,
//                      m = max(m_max, 1 kg): the largest payload adds 30 %;
//   inertia            J = 0.2 Fc_bar / a, a = max(a_max, 1 rad/s^2): at the peak
//                      acceleration inertia adds a fifth of the Coulomb torque;
//   lugre              sigma0 = Fs_bar / 1e-3 rad (the breakaway torque deflects the
//                      bristles by a milliradian), sigma1 = sigma0 * 1e-3 s (a bristle time
//                      constant of a millisecond).
// Parameters of `base` keep their values. Throws std::invalid_argument for an effect
// already in `base`, or for a default the sizes cannot give (quadratic-viscous when
// v_max = 0).
ParameterizedModel WithDefaultEffects(const ParameterizedModel& base,
                                      const std::vector<Effect>& effects,
                                      const MotionSizes& sizes);

// An effect to hide in synthetic data, with values for some of its parameters, as
// `frictune generate --effect` names it: "NAME[:key=value,...]", each key an option of
// the effect (harmonics=K, reference=T0) or one of its parameters, e.g.
// "position-ripple:harmonics=3,ripple_a1=0.2".
struct HiddenEffect {
  Effect effect;
  std::vector<std::pair<std::string, double>> values;  // parameter name -> value
};
// Throws std::invalid_argument naming the effect and the bad key or value.
HiddenEffect ParseHiddenEffect(const std::string& specification);

// WithDefaultEffects for the hidden effects, then each given value in place of its
// default. Throws as WithDefaultEffects for a default that is not replaced.
ParameterizedModel WithHiddenEffects(const ParameterizedModel& base,
                                     const std::vector<HiddenEffect>& hidden,
                                     const MotionSizes& sizes);

}  // namespace frictune
