#pragma once

#include <string>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune::effects {

// temperature: Coulomb and viscous coefficients that change with temperature, linearised
// about a reference temperature T0 (the data's mean when first fitted):
//   Fc(T) = Fc + kc_temp (T - T0),   sigma(T) = sigma + kv_temp (T - T0),
// on both branches. A gearbox's oil thins as it warms, so the viscous term falls.
// Parameters: kc_temp [N*m/degC], kv_temp [N*m*s/(rad*degC)].
struct Temperature {
  // No temperature, the reference's or a sample's, lies at or below it.
  static constexpr double kAbsoluteZero = -273.15;  // [degC]
  // kAbsoluteZero as messages write it, "-273.15".
  static std::string AbsoluteZeroText();

  static EffectInfo Info();
  static std::vector<ParameterSpec> Parameters(const Effect& effect, const DataScale& scale);

  template <typename T>
  static void Modify(const T* p, const Effect& effect, const FrictionSample& sample,
                     StribeckTerms<T>* terms) {
    const double excess = sample.temperature - effect.reference_temperature;
    terms->coulomb += p[0] * excess;
    terms->viscous += p[1] * excess;
  }
};

}  // namespace frictune::effects
