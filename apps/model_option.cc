#include "model_option.h"

#include <stdexcept>
#include <vector>

#include "frictune/friction/effect.h"

namespace frictune::cli {

FrictionModel ParseModel(const std::string& text) {
  std::string rest = text;
  if (rest.rfind("base", 0) == 0) rest = rest.substr(4);
  if (rest.empty()) return FrictionModel();
  if (rest.find('+') == std::string::npos) return FrictionModel(ParseEffectList(rest));
  std::vector<Effect> effects;
  std::size_t begin = rest[0] == '+' ? 1 : 0;
  while (begin <= rest.size()) {
    const std::size_t end = rest.find('+', begin);
    const std::string item = rest.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (item.empty()) throw std::invalid_argument("empty effect name in '" + text + "'");
    effects.push_back(ParseEffect(item));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return FrictionModel(effects);
}

CLI::Option* AddModelOption(CLI::App& command, std::string* model) {
  return command
      .add_option("--model", *model,
                  "The model to diagnose: base, or base with effects, '+EFFECT[+EFFECT...]'\n"
                  "(e.g. +quadratic-viscous+position-ripple:harmonics=3)")
      ->capture_default_str()
      ->check([](const std::string& text) {
        try {
          ParseModel(text);
        } catch (const std::invalid_argument& error) {
          return std::string(error.what());
        }
        return std::string();
      });
}

}  // namespace frictune::cli
