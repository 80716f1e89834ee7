// Tune scenario files (ScenarioFileFromJson, what `frictune tune --scenarios` reads) on
// arbitrary JSON: either objective settings that validate and scenarios that each hold a
// positive weight and resolved friction, or std::invalid_argument naming the source. A
// scenario with "identified_compensation" runs its sweep and separable fit here too.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "frictune/tune/scenario_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return 0;  // not JSON: ReadJsonFile's error, not this one's
  try {
    const frictune::ScenarioFile file =
        frictune::ScenarioFileFromJson(json, "fuzz.json", frictune::SimulationConfig{});
    file.settings.Validate();
    if (file.scenarios.empty()) std::abort();
    for (const frictune::TuneScenario& scenario : file.scenarios) {
      if (!(scenario.weight > 0.0 && std::isfinite(scenario.weight))) std::abort();
      for (double p : scenario.config.compensation_friction.model.params) {
        if (std::isnan(p)) std::abort();
      }
    }
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).rfind("fuzz.json", 0) != 0) std::abort();
  }
  return 0;
}
