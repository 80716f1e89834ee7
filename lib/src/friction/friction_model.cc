#include "frictune/friction/friction_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace frictune {
namespace {

std::vector<ParameterSpec> EffectParameters(const Effect& effect, const DataScale& scale) {
  switch (effect.kind) {
    case EffectKind::kStribeckExponent:
      return effects::StribeckExponent::Parameters(effect, scale);
    case EffectKind::kTemperature:
      return effects::Temperature::Parameters(effect, scale);
    case EffectKind::kLoadDependent:
      return effects::LoadDependent::Parameters(effect, scale);
    case EffectKind::kLugre:
      return effects::Lugre::Parameters(effect, scale);
    case EffectKind::kQuadraticViscous:
      return effects::QuadraticViscous::Parameters(effect, scale);
    case EffectKind::kPositionRipple:
      return effects::PositionRipple::Parameters(effect, scale);
    case EffectKind::kInertia:
      return effects::Inertia::Parameters(effect, scale);
  }
  return {};
}

}  // namespace

FrictionModel::FrictionModel(std::vector<Effect> effects) : effects_(std::move(effects)) {
  std::stable_sort(effects_.begin(), effects_.end(),
                   [](const Effect& a, const Effect& b) { return a.kind < b.kind; });
  for (std::size_t e = 0; e + 1 < effects_.size(); ++e) {
    if (effects_[e].kind == effects_[e + 1].kind) {
      throw std::invalid_argument("the model names " + InfoOf(effects_[e].kind).name + " twice");
    }
  }
  for (const Effect& effect : effects_) {
    if (effect.harmonics < 1 || effect.harmonics > 8) {
      throw std::invalid_argument("position-ripple harmonics must be from 1 to 8, while " +
                                  std::to_string(effect.harmonics) + " was given");
    }
    offsets_.push_back(parameter_count_);
    parameter_count_ += static_cast<int>(EffectParameters(effect, DataScale{}).size());
  }
}

bool FrictionModel::Has(EffectKind kind) const { return Find(kind) != nullptr; }

const Effect* FrictionModel::Find(EffectKind kind) const {
  for (const Effect& effect : effects_) {
    if (effect.kind == kind) return &effect;
  }
  return nullptr;
}

int FrictionModel::OffsetOf(EffectKind kind) const {
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    if (effects_[e].kind == kind) return offsets_[e];
  }
  return -1;
}

std::vector<std::string> FrictionModel::EffectNames() const {
  std::vector<std::string> names;
  for (const Effect& effect : effects_) names.push_back(InfoOf(effect.kind).name);
  return names;
}

std::string FrictionModel::Description() const {
  std::string text = "base";
  for (const Effect& effect : effects_) text += " + " + EffectSpecification(effect);
  return text;
}

FrictionModel FrictionModel::With(const Effect& effect) const {
  if (Has(effect.kind)) {
    throw std::invalid_argument("the model has " + InfoOf(effect.kind).name + " already");
  }
  std::vector<Effect> effects = effects_;
  effects.push_back(effect);
  return FrictionModel(effects);
}

void FrictionModel::AdaptTo(const DataScale& scale) {
  for (Effect& effect : effects_) {
    if (effect.kind == EffectKind::kTemperature && !std::isfinite(effect.reference_temperature)) {
      effect.reference_temperature = scale.temperature_mean;
    }
  }
}

ParameterLayout FrictionModel::Layout(const DataScale& scale) const {
  std::vector<ParameterSpec> specs = StribeckParameterSpecs(scale);
  for (const Effect& effect : effects_) {
    const std::vector<ParameterSpec> more = EffectParameters(effect, scale);
    specs.insert(specs.end(), more.begin(), more.end());
  }
  if (IsDynamic()) {
    // LuGre's state depends on every parameter of the curve: nothing stays linear.
    for (ParameterSpec& spec : specs) spec.linear = false;
  }
  return ParameterLayout(std::move(specs));
}

std::vector<std::string> FrictionModel::ParameterNames() const {
  return Layout(DataScale{}).Names();
}

std::vector<std::string> FrictionModel::RequiredColumns() const {
  std::vector<std::string> columns;
  for (const Effect& effect : effects_) {
    for (const std::string& column : InfoOf(effect.kind).columns) {
      if (std::find(columns.begin(), columns.end(), column) == columns.end()) {
        columns.push_back(column);
      }
    }
  }
  return columns;
}

bool FrictionModel::operator==(const FrictionModel& other) const {
  if (effects_.size() != other.effects_.size()) return false;
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    const Effect& a = effects_[e];
    const Effect& b = other.effects_[e];
    const bool same_reference =
        a.reference_temperature == b.reference_temperature ||
        (std::isnan(a.reference_temperature) && std::isnan(b.reference_temperature));
    if (a.kind != b.kind || a.harmonics != b.harmonics || !same_reference) return false;
  }
  return true;
}

}  // namespace frictune
