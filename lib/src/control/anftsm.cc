#include "frictune/control/anftsm.h"

#include <algorithm>
#include <cmath>

#include "frictune/validation.h"

namespace frictune {

AnftsmController::AnftsmController(const AnftsmSettings& settings, const NominalModel& model,
                                   double sample_time_s)
    : settings_(settings), model_(model), sample_time_s_(sample_time_s),
      estimate_(settings.initial_estimate) {
  const AnftsmSettings& s = settings;
  RequireBetween("anftsm.a2", s.a2, 1.0, 2.0);
  RequireAbove("anftsm.a1", s.a1, s.a2);
  RequireAbove("anftsm.k1", s.k1, 0.0);
  RequireAbove("anftsm.k2", s.k2, 0.0);
  RequireAtLeast("anftsm.k", s.k, 0.0);
  RequireAbove("anftsm.eta", s.eta, 0.0);
  RequireAbove("anftsm.gamma", s.gamma, 0.0);
  RequireAbove("anftsm.estimate_limit", s.estimate_limit, 0.0);
  RequireInRange("anftsm.initial_estimate", s.initial_estimate, 0.0, s.estimate_limit);
  RequireAtLeast("anftsm.adaptation_dead_zone", s.adaptation_dead_zone, 0.0);
  s.switching.Validate("anftsm");
  RequireAbove("control.sample_time", sample_time_s, 0.0);
}

double AnftsmController::SlidingVariable(double error, double error_rate) const {
  return error + settings_.k1 * SignedPower(error, settings_.a1) +
         settings_.k2 * SignedPower(error_rate, settings_.a2);
}

ControllerOutput AnftsmController::Update(const ControllerInput& input) {
  const AnftsmSettings& p = settings_;
  const double e = input.Error();
  const double de = input.ErrorRate();
  const double s = SlidingVariable(e, de);
  // Eq. (15): dividing eq. (11) by k2 a2 |e'|^(a2-1) turns e' / |e'|^(a2-1) into
  // |e'|^(2-a2) sgn(e'), so every exponent here is positive and nothing divides by e'.
  const double surface_cancel = -SignedPower(de, 2.0 - p.a2) / (p.k2 * p.a2) *
                                (1.0 + p.k1 * p.a1 * std::pow(std::abs(e), p.a1 - 1.0));
  const double acceleration = input.reference_acceleration + surface_cancel - p.k * s -
                              (estimate_ + p.eta) * p.switching(s);
  ControllerOutput output;
  output.current = model_.Current(input.angle, input.speed, acceleration);
  output.sliding_variable = s;
  output.uncertainty_estimate = estimate_;
  if (std::abs(s) > p.adaptation_dead_zone) {
    const double rate = p.gamma * p.k2 * p.a2 * std::pow(std::abs(de), p.a2 - 1.0) * std::abs(s);
    estimate_ = std::min(estimate_ + sample_time_s_ * rate, p.estimate_limit);  // eq. (14)
  }
  return output;
}

}  // namespace frictune
