#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "frictune/identify/comparison.h"

namespace frictune {

// One terminal table, a column per method: the eight parameters, J_e, RMS, evaluations,
// wall time and how far J_e lies above the best method's, with the best one marked.
std::string FormatComparisonTable(const MethodComparison& comparison);

// The compare JSON of the contract: {"fits": [identify objects], "best": method}.
nlohmann::json ComparisonToJson(const MethodComparison& comparison);

}  // namespace frictune
