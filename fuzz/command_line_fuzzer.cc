// The small parsers behind command-line values: --bound NAME=LOWER:UPPER, --set KEY=VALUE,
// --speeds, --add EFFECT[:option=value][,...] and generate's --effect
// NAME[:key=value,...]. The first byte chooses the parser (0 bound, 1 set, 2 speeds,
// 3 effects, 4 a hidden effect, modulo 5), the rest is the value as typed. Each either
// gives a result that keeps its promises or throws std::invalid_argument.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "frictune/data/speed_sweep.h"
#include "frictune/friction/friction_model.h"
#include "frictune/friction/model_json.h"
#include "frictune/friction/synthetic.h"
#include "frictune/sim/config.h"

namespace {

void Require(bool condition) {
  if (!condition) std::abort();
}

// On the layout of a model with every effect, so that every parameter name parses.
void Bound(const std::string& value) {
  std::vector<frictune::Effect> all;
  for (const frictune::EffectInfo& info : frictune::EffectLibrary()) {
    frictune::Effect effect;
    effect.kind = info.kind;
    all.push_back(effect);
  }
  const frictune::ParameterLayout layout =
      frictune::FrictionModel(all).Layout(frictune::DataScale{});
  frictune::ParameterBounds bounds = layout.DefaultBounds();
  layout.ApplyBound(value, &bounds);
  layout.Validate(bounds);
  for (int i = 0; i < layout.size(); ++i) {
    Require(std::isfinite(bounds.lower[i]) && bounds.lower[i] < bounds.upper[i]);
  }
}

void Effects(const std::string& value) {
  const frictune::FrictionModel model(frictune::ParseEffectList(value));
  Require(static_cast<int>(model.ParameterNames().size()) == model.ParameterCount());
  // The model's own specifications read back as the same model.
  std::string again;
  for (const frictune::Effect& effect : model.effects()) {
    again += (again.empty() ? "" : ",") + frictune::EffectSpecification(effect);
  }
  if (!again.empty()) Require(frictune::FrictionModel(frictune::ParseEffectList(again)) == model);
}

void Set(const std::string& value) {
  frictune::SimulationConfig config;
  frictune::ApplyConfigOverride(value, &config);
  frictune::ConfigToJson(config).dump();
}

void Speeds(const std::string& value) {
  const std::vector<double> speeds = frictune::ParseSpeedSweep(value);
  Require(!speeds.empty());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    Require(std::isfinite(speeds[i]) && speeds[i] != 0.0);
    if (i > 0) Require(speeds[i - 1] <= speeds[i]);
  }
}

// The effect hidden in generated data: the Table 2 model with it, on a sweep, has every
// parameter finite and the values given in place of the defaults.
void Hidden(const std::string& value) {
  const frictune::HiddenEffect hidden = frictune::ParseHiddenEffect(value);
  frictune::SyntheticMotion sweep;
  sweep.speeds = frictune::ParseSpeedSweep("log:0.02:5:10");
  const frictune::ParameterizedModel truth =
      frictune::WithHiddenEffects(frictune::PaperTable2Model(), {hidden}, frictune::SizesOf(sweep));
  Require(static_cast<int>(truth.params.size()) == truth.model.ParameterCount());
  for (double p : truth.params) Require(std::isfinite(p));
  const std::vector<std::string> names = truth.model.ParameterNames();
  for (const auto& [name, given] : hidden.values) {
    const auto at = std::find(names.begin(), names.end(), name);
    Require(at != names.end() && truth.params[at - names.begin()] == given);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string value(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 5) {
      case 0:
        Bound(value);
        break;
      case 1:
        Set(value);
        break;
      case 2:
        Speeds(value);
        break;
      case 3:
        Effects(value);
        break;
      default:
        Hidden(value);
        break;
    }
  } catch (const std::invalid_argument&) {
    // A refused value: what the command line turns into exit 2.
  }
  return 0;
}
