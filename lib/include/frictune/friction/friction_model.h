#pragma once

#include <string>
#include <vector>

#include "frictune/friction/data_scale.h"
#include "frictune/friction/effect.h"
#include "frictune/friction/effects/inertia.h"
#include "frictune/friction/effects/load_dependent.h"
#include "frictune/friction/effects/lugre.h"
#include "frictune/friction/effects/position_ripple.h"
#include "frictune/friction/effects/quadratic_viscous.h"
#include "frictune/friction/effects/stribeck_exponent.h"
#include "frictune/friction/effects/temperature.h"
#include "frictune/friction/friction_sample.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/friction/stribeck.h"

namespace frictune {

// The state a friction model carries from one sample to the next: LuGre's bristle
// deflection; nothing for a static model.
template <typename T>
using FrictionState = effects::LugreState<T>;

// A friction model: the asymmetric Stribeck model of eq. (25)/(27) plus an ordered list
// of physical effects (effect.h, docs/effects.md). Its parameters are one vector: the
// base model's eight in eq. (27) order, then each effect's, as Layout() describes them.
//
// Torque() is the one definition of the model, templated on the scalar so that the GA,
// NLopt, Ceres (autodiff jets), the uncertainty estimate and the simulator's plant all
// evaluate the same function.
class FrictionModel {
 public:
  // The base model, no effects.
  FrictionModel() = default;
  // The base model with `effects`, in any order (kept in the canonical order of
  // EffectKind). Throws std::invalid_argument for an effect named twice or bad options.
  explicit FrictionModel(std::vector<Effect> effects);

  const std::vector<Effect>& effects() const { return effects_; }
  bool IsBase() const { return effects_.empty(); }
  bool Has(EffectKind kind) const;
  const Effect* Find(EffectKind kind) const;
  // True with LuGre: the torque depends on the history of the samples, in time order.
  bool IsDynamic() const { return Has(EffectKind::kLugre); }
  // The effect names in order, as the fit JSON's "model" lists them.
  std::vector<std::string> EffectNames() const;
  // "base" or "base + quadratic-viscous + position-ripple(harmonics=3)".
  std::string Description() const;
  // The model with one more effect; throws std::invalid_argument when it is present.
  FrictionModel With(const Effect& effect) const;
  // Sets options that depend on the data the model is fitted to (the temperature
  // effect's reference temperature, when not given) from its scale.
  void AdaptTo(const DataScale& scale);

  // The parameters with default bounds scaled to the data.
  ParameterLayout Layout(const DataScale& scale) const;
  // The parameters' names in order (the same for any scale).
  std::vector<std::string> ParameterNames() const;
  int ParameterCount() const { return parameter_count_; }
  // Index of the first parameter of an effect of the model; -1 when absent.
  int OffsetOf(EffectKind kind) const;
  // The columns the model reads beside speed and torque (e.g. "position").
  std::vector<std::string> RequiredColumns() const;

  // Friction torque [N*m] at one sample. `p` holds ParameterCount() values; T is double
  // or a Ceres Jet, the sample is data. `state` carries LuGre's bristle deflection
  // between samples of a time-ordered log (null: steady state at every sample); a static
  // model ignores it. At exactly zero speed a static model returns 0 (no steady speed,
  // no steady friction; the simulator regularises the model near zero itself).
  template <typename T>
  T Torque(const T* p, const FrictionSample& sample, FrictionState<T>* state = nullptr) const;

  bool operator==(const FrictionModel& other) const;

 private:
  std::vector<Effect> effects_;
  std::vector<int> offsets_;  // first parameter of each effect
  int parameter_count_ = StribeckParameters::kSize;
};

template <typename T>
T FrictionModel::Torque(const T* p, const FrictionSample& sample, FrictionState<T>* state) const {
  const double v = sample.speed;
  const bool dynamic = IsDynamic();
  if (v == 0.0 && !dynamic) return T(0.0);
  StribeckTerms<T> terms = StribeckBranch(p, v);
  T torque(0.0);
  bool formed = false;
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    const Effect& effect = effects_[e];
    const T* q = p + offsets_[e];
    // Effects come in canonical order: those that change the Stribeck terms first.
    if (!formed && effect.kind >= EffectKind::kLugre) {
      formed = true;
      torque = effect.kind == EffectKind::kLugre ? effects::Lugre::Torque(q, terms, sample, state)
                                                 : SteadyStribeckTorque(terms, v);
      if (effect.kind == EffectKind::kLugre) continue;
    }
    switch (effect.kind) {
      case EffectKind::kStribeckExponent:
        effects::StribeckExponent::Modify(q, &terms);
        break;
      case EffectKind::kTemperature:
        effects::Temperature::Modify(q, effect, sample, &terms);
        break;
      case EffectKind::kLoadDependent:
        effects::LoadDependent::Modify(q, sample, &terms);
        break;
      case EffectKind::kLugre:
        break;  // formed above
      case EffectKind::kQuadraticViscous:
        torque += effects::QuadraticViscous::Add(q, terms, v);
        break;
      case EffectKind::kPositionRipple:
        torque += effects::PositionRipple::Add(q, effect, sample);
        break;
      case EffectKind::kInertia:
        torque += effects::Inertia::Add(q, sample);
        break;
    }
  }
  if (!formed) torque = SteadyStribeckTorque(terms, v);
  return torque;
}

}  // namespace frictune
