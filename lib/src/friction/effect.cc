#include "frictune/friction/effect.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"
#include "frictune/friction/effects/inertia.h"
#include "frictune/friction/effects/load_dependent.h"
#include "frictune/friction/effects/lugre.h"
#include "frictune/friction/effects/position_ripple.h"
#include "frictune/friction/effects/quadratic_viscous.h"
#include "frictune/friction/effects/stribeck_exponent.h"
#include "frictune/friction/effects/temperature.h"

namespace frictune {
namespace {

std::vector<std::string> LibraryNames() {
  std::vector<std::string> names;
  for (const auto& info : EffectLibrary()) names.push_back(info.name);
  return names;
}

void ApplyOption(const std::string& specification, const std::string& option, Effect* effect) {
  const auto equals = option.find('=');
  const std::string key = option.substr(0, equals);
  double value = 0.0;
  if (equals == std::string::npos ||
      ParseNumber(option.substr(equals + 1), &value) != NumberParse::kOk) {
    throw std::invalid_argument("effect '" + specification + "': option '" + option +
                                "' is not of the form NAME=NUMBER");
  }
  if (effect->kind == EffectKind::kPositionRipple && key == "harmonics") {
    if (value != std::floor(value) || value < 1 || value > 8) {
      throw std::invalid_argument("effect '" + specification +
                                  "': harmonics must be a whole number from 1 to 8, while " +
                                  option.substr(equals + 1) + " was given");
    }
    effect->harmonics = static_cast<int>(value);
    return;
  }
  if (effect->kind == EffectKind::kTemperature && key == "reference") {
    if (value <= effects::Temperature::kAbsoluteZero) {
      throw std::invalid_argument("effect '" + specification +
                                  "': reference is a temperature in degC, above absolute zero "
                                  "(" + effects::Temperature::AbsoluteZeroText() + "), while " +
                                  option.substr(equals + 1) +
                                  " was given");
    }
    effect->reference_temperature = value;
    return;
  }
  const std::string& options = InfoOf(effect->kind).options;
  throw std::invalid_argument("effect '" + specification + "': unknown option '" + key + "' (" +
                              (options.empty() ? InfoOf(effect->kind).name + " takes no options"
                                               : "its options: " + options) +
                              ")");
}

}  // namespace

const std::vector<EffectInfo>& EffectLibrary() {
  static const std::vector<EffectInfo> library = {
      effects::StribeckExponent::Info(), effects::Temperature::Info(),
      effects::LoadDependent::Info(),    effects::Lugre::Info(),
      effects::QuadraticViscous::Info(), effects::PositionRipple::Info(),
      effects::Inertia::Info(),
  };
  return library;
}

const EffectInfo& InfoOf(EffectKind kind) { return EffectLibrary()[static_cast<int>(kind)]; }

Effect ParseEffect(const std::string& specification) {
  const auto colon = specification.find(':');
  const std::string name = specification.substr(0, colon);
  Effect effect;
  bool found = false;
  for (const auto& info : EffectLibrary()) {
    if (info.name == name) {
      effect.kind = info.kind;
      found = true;
    }
  }
  if (!found) {
    const std::vector<std::string> names = LibraryNames();
    const std::string suggestion = DidYouMean(name, names);
    throw std::invalid_argument("unknown effect '" + name + "' (" +
                                (suggestion.empty() ? "" : suggestion + " ") +
                                "the effects: " + JoinText(names, ", ") +
                                "; `frictune effects` describes them)");
  }
  if (colon == std::string::npos) return effect;
  std::size_t begin = colon + 1;
  while (true) {
    const std::size_t end = specification.find(',', begin);
    ApplyOption(specification, specification.substr(begin, end - begin), &effect);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return effect;
}

std::vector<Effect> ParseEffectList(const std::string& list) {
  std::vector<Effect> effects;
  std::size_t begin = 0;
  while (true) {
    std::size_t end = list.find(',', begin);
    // An option list "name:a=1,b=2" continues after a comma that is followed by "key=".
    while (end != std::string::npos) {
      const std::size_t next = list.find_first_of(",=:", end + 1);
      if (next == std::string::npos || list[next] != '=') break;
      end = list.find(',', end + 1);
    }
    const std::string item = list.substr(begin, end == std::string::npos ? end : end - begin);
    if (item.empty()) {
      throw std::invalid_argument("effect list '" + list +
                                  "' has an empty entry (e.g. quadratic-viscous,position-ripple)");
    }
    const Effect effect = ParseEffect(item);
    for (const auto& other : effects) {
      if (other.kind == effect.kind) {
        throw std::invalid_argument("effect list '" + list + "' names " +
                                    InfoOf(effect.kind).name + " twice");
      }
    }
    effects.push_back(effect);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return effects;
}

std::vector<std::pair<std::string, double>> EffectOptions(const Effect& effect) {
  std::vector<std::pair<std::string, double>> options;
  if (effect.kind == EffectKind::kPositionRipple && effect.harmonics != Effect{}.harmonics) {
    options.emplace_back("harmonics", effect.harmonics);
  }
  if (effect.kind == EffectKind::kTemperature && std::isfinite(effect.reference_temperature)) {
    options.emplace_back("reference", effect.reference_temperature);
  }
  return options;
}

std::string EffectSpecification(const Effect& effect) {
  std::string text = InfoOf(effect.kind).name;
  char separator = ':';
  for (const auto& [name, value] : EffectOptions(effect)) {
    // The shortest text that reads back as the same double.
    char number[32];
    const std::to_chars_result written = std::to_chars(number, number + sizeof number, value);
    text += separator + name + "=" + std::string(number, written.ptr);
    separator = ',';
  }
  return text;
}

}  // namespace frictune
