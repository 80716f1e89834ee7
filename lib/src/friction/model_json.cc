#include "frictune/friction/model_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "frictune/data/csv_text.h"
#include "frictune/data/nearest_names.h"
#include "frictune/data/parse_number.h"

namespace frictune {

void WriteModelJson(const FrictionModel& model, nlohmann::json* object) {
  nlohmann::json names = nlohmann::json::array();
  nlohmann::json options = nlohmann::json::object();
  for (const Effect& effect : model.effects()) {
    const std::string name = InfoOf(effect.kind).name;
    names.push_back(name);
    for (const auto& [option, value] : EffectOptions(effect)) options[name][option] = value;
  }
  (*object)["model"] = names;
  if (!options.empty()) (*object)["effect_options"] = options;
}

FrictionModel ReadModelJson(const nlohmann::json& object, const std::string& source) {
  const nlohmann::json& list = object.at("model");
  if (!list.is_array()) {
    throw std::invalid_argument(source + ": \"model\" must be a list of effect names, while " +
                                list.dump() + " was given");
  }
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json& options = object.contains("effect_options") ? object.at("effect_options") : none;
  if (!options.is_object()) {
    throw std::invalid_argument(source + ": \"effect_options\" must be an object of effect names, while " +
                                options.dump() + " was given");
  }
  std::vector<Effect> effects;
  std::vector<std::string> names;
  for (const auto& entry : list) {
    if (!entry.is_string()) {
      throw std::invalid_argument(source + ": \"model\" entry " + entry.dump() +
                                  " is not an effect name");
    }
    std::string specification = entry.get<std::string>();
    const std::string name = specification.substr(0, specification.find(':'));
    if (options.contains(name)) {
      const nlohmann::json& given = options.at(name);
      if (!given.is_object()) {
        throw std::invalid_argument(source + ": effect_options." + name + " must be an object, while " +
                                    given.dump() + " was given");
      }
      for (const auto& [key, value] : given.items()) {
        if (!value.is_number()) {
          throw std::invalid_argument(source + ": effect_options." + name + "." + key +
                                      " must be a number, while " + value.dump() + " was given");
        }
        char number[32];
        std::snprintf(number, sizeof number, "%.17g", value.get<double>());
        specification += (specification.find(':') == std::string::npos ? ":" : ",") + key + "=" + number;
      }
    }
    try {
      effects.push_back(ParseEffect(specification));
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument(source + ": " + error.what());
    }
    names.push_back(name);
  }
  for (const auto& [name, given] : options.items()) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw std::invalid_argument(source + ": effect_options names " + name +
                                  ", which is not in \"model\"");
    }
  }
  try {
    return FrictionModel(effects);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": " + error.what());
  }
}

ParameterizedModel ParameterizedModelFromJson(const nlohmann::json& json,
                                              const std::string& source) {
  const bool is_fit = json.is_object() && json.contains("params");
  const nlohmann::json& params = is_fit ? json.at("params") : json;
  if (!params.is_object()) {
    throw std::invalid_argument(source + ": expected an object of friction parameters");
  }
  ParameterizedModel result;
  if (is_fit && json.contains("model")) {
    result.model = ReadModelJson(json, source);
  } else if (!is_fit) {
    // A plain object: the effects whose parameters it names.
    std::vector<Effect> effects;
    for (const EffectInfo& info : EffectLibrary()) {
      Effect effect;
      effect.kind = info.kind;
      const FrictionModel probe({effect});
      const std::string first = probe.ParameterNames()[StribeckParameters::kSize];
      if (!params.contains(first)) continue;
      // The ripple's harmonics are as many as its highest amplitude named.
      if (effect.kind == EffectKind::kPositionRipple) effect.harmonics = 1;
      while (effect.kind == EffectKind::kPositionRipple && effect.harmonics < 8 &&
             params.contains("ripple_a" + std::to_string(effect.harmonics + 1))) {
        ++effect.harmonics;
      }
      effects.push_back(effect);
    }
    result.model = FrictionModel(effects);
  }
  if (result.model.Has(EffectKind::kTemperature) &&
      !std::isfinite(result.model.Find(EffectKind::kTemperature)->reference_temperature)) {
    throw std::invalid_argument(source + ": the temperature effect needs its reference "
                                "temperature (\"temperature:reference=T0\" in \"model\")");
  }
  const std::vector<std::string> names = result.model.ParameterNames();
  for (const auto& [name, value] : params.items()) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    const std::string suggestion = DidYouMean(name, names);
    throw std::invalid_argument(source + ": parameter '" + name + "' is not one of the model's (" +
                                (suggestion.empty() ? "" : suggestion + " ") + "the model " +
                                result.model.Description() + " has " + JoinText(names, ", ") + ")");
  }
  result.params.resize(names.size());
  std::vector<bool> known(names.size(), false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!params.contains(names[i])) {
      throw std::invalid_argument(source + ": missing parameter '" + names[i] + "'");
    }
    const nlohmann::json& value = params.at(names[i]);
    if (value.is_null()) continue;
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw std::invalid_argument(source + ": parameter '" + names[i] + "' is " + value.dump() +
                                  ", not a finite number");
    }
    result.params[i] = value.get<double>();
    known[i] = true;
  }
  // A branch without data was reported as nulls: it mirrors the branch that was fitted.
  const ParameterLayout layout = result.model.Layout(DataScale{});
  for (int missing = 0; missing < 2; ++missing) {
    const ParameterGroup group = missing == 0 ? ParameterGroup::kPositive : ParameterGroup::kNegative;
    bool any_null = false;
    for (int i = 0; i < layout.size(); ++i) {
      if (layout[i].group == group && !known[i]) any_null = true;
    }
    if (!any_null) continue;
    for (int i = 0; i < layout.size(); ++i) {
      if (layout[i].group == ParameterGroup::kShared && !known[i]) {
        throw std::invalid_argument(source + ": parameter '" + names[i] + "' is null");
      }
      if (layout[i].group != group) continue;
      // The partner of a branch parameter: the same name with the other suffix.
      const std::string& name = names[i];
      const std::string partner =
          name.substr(0, name.size() - 4) + (missing == 0 ? "_neg" : "_pos");
      const int j = layout.IndexOf(partner);
      if (!known[j]) {
        throw std::invalid_argument(source + ": parameters '" + name + "' and '" + partner +
                                    "' are both null: neither branch was identified");
      }
      result.params[i] = result.params[j];
      known[i] = true;
    }
    result.notes.push_back(std::string(source) + ": the " +
                           (missing == 0 ? "positive" : "negative") +
                           " branch was not identified (null parameters); it mirrors the " +
                           (missing == 0 ? "negative" : "positive") + " branch");
  }
  try {
    layout.ValidateValues(result.params);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(source + ": " + error.what());
  }
  return result;
}

nlohmann::json ReadJsonFile(const std::string& path) {
  const std::string text = ReadTextFile(path);  // names a missing file or a folder
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {  // a syntax error, a number too large
    throw std::invalid_argument(path + ": not valid JSON (" + error.what() + ")");
  }
}

ParameterizedModel PaperTable2Model() {
  ParameterizedModel table2;
  const StribeckParameters p = StribeckParameters::PaperTable2();
  table2.params.assign(p.values.begin(), p.values.end());
  return table2;
}

}  // namespace frictune
