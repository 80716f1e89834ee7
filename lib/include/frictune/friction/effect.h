#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace frictune {

// The physical effects a friction model can add to the base Stribeck model, in the
// canonical order in which they are evaluated (docs/effects.md): first those that change
// the branch's Stribeck coefficients, then the dynamic LuGre state, then additive terms.
// The order the user names them in does not matter: a model keeps them in this order.
enum class EffectKind {
  kStribeckExponent,
  kTemperature,
  kLoadDependent,
  kLugre,
  kQuadraticViscous,
  kPositionRipple,
  kInertia,
};

// What the effect is, for `frictune effects`, the docs and the messages.
struct EffectInfo {
  EffectKind kind;
  std::string name;      // the contract's name, e.g. "quadratic-viscous"
  std::string equation;  // the term, in the notation of docs/effects.md
  std::string physics;   // one sentence
  std::vector<std::string> columns;  // CSV columns it needs (any one of a '|' list)
  std::string options;   // its options, e.g. "harmonics=K (1-8, default 2)"; may be empty
  std::string reference; // where the physics comes from
};

// One effect of a model with its options.
struct Effect {
  EffectKind kind = EffectKind::kQuadraticViscous;
  int harmonics = 2;  // position-ripple: harmonics K of the ripple period, 1..8
  // temperature: the temperature the base coefficients hold at [degC]; NaN until set from
  // the data's mean when the model is first fitted.
  double reference_temperature = std::numeric_limits<double>::quiet_NaN();
};

// Every effect, in canonical order.
const std::vector<EffectInfo>& EffectLibrary();
const EffectInfo& InfoOf(EffectKind kind);
// The effect named `name` with options "NAME[:option=value,...]", e.g. "position-ripple:
// harmonics=3". Throws std::invalid_argument naming the unknown effect or option.
Effect ParseEffect(const std::string& specification);
// "a,b,c" -> effects. Throws as ParseEffect, and for a repeated effect.
std::vector<Effect> ParseEffectList(const std::string& list);
// The effect's options that differ from their defaults, as ParseEffect names them:
// ("harmonics", K) for a ripple of K != 2, ("reference", T0) for a temperature effect
// whose reference is set.
std::vector<std::pair<std::string, double>> EffectOptions(const Effect& effect);
// The specification ParseEffect reads back as the same effect, "NAME[:option=value,...]"
// with EffectOptions, each value in the shortest text that gives the same double.
std::string EffectSpecification(const Effect& effect);

}  // namespace frictune
