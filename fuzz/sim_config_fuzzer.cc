// The simulation configuration file (ApplyConfigJson) on arbitrary JSON: it either
// applies the keys or throws std::invalid_argument naming the source; what it applied
// writes back (ConfigToJson) and reads again to the same configuration. A configuration
// whose frictions are built in (no file to read) then resolves them (ResolveFriction,
// the unmodelled effects parsed and sized) into finite parameters, or throws
// std::invalid_argument.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "frictune/sim/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return 0;  // not JSON: the file reader's error, not this one's
  frictune::SimulationConfig config;
  try {
    frictune::ApplyConfigJson(json, "fuzz.json", &config);
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).rfind("fuzz.json", 0) != 0) std::abort();
    return 0;
  }
  const nlohmann::json written = frictune::ConfigToJson(config);
  frictune::SimulationConfig again;
  frictune::ApplyConfigJson(written, "written", &again);
  if (frictune::ConfigToJson(again) != written) std::abort();
  const auto built_in = [](const std::string& name) {
    return name == "paper-table2" || name == "none" || name == "off" || name == "model" ||
           name == "on";
  };
  if (!built_in(config.friction_model) || !built_in(config.friction_compensation)) return 0;
  try {
    frictune::ResolveFriction(&config);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  for (double p : config.plant_friction.model.params) {
    if (!std::isfinite(p)) std::abort();
  }
  return 0;
}
