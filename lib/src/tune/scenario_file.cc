#include "frictune/tune/scenario_file.h"

#include <stdexcept>

namespace frictune {

ScenarioFile ScenarioFileFromJson(const nlohmann::json& file, const std::string& source,
                                  const SimulationConfig& base) {
  ScenarioFile read;
  ApplyObjectiveJson(file, source, &read.settings);
  if (!file.contains("scenarios")) {
    throw std::invalid_argument(source + ": no \"scenarios\" list");
  }
  read.scenarios = ScenariosFromJson(file["scenarios"], source, base);
  return read;
}

}  // namespace frictune
