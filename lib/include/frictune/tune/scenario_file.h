#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/sim/config.h"
#include "frictune/tune/objective.h"
#include "frictune/tune/scenario.h"

namespace frictune {

// A scenario file as `frictune tune --scenarios` reads it (data/tune_scenarios.json): the
// objective's settings ("combine", "weights", "requirements", ...: ApplyObjectiveJson)
// and its "scenarios" list (ScenariosFromJson) on the base configuration.
struct ScenarioFile {
  ObjectiveSettings settings;
  std::vector<TuneScenario> scenarios;
};

// Throws std::invalid_argument naming `source`, and the scenario and key where one is bad.
ScenarioFile ScenarioFileFromJson(const nlohmann::json& file, const std::string& source,
                                  const SimulationConfig& base);

}  // namespace frictune
