#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "frictune/friction/stribeck.h"
#include "frictune/identify/fit.h"

namespace frictune {

// The identify JSON object of the contract: method, params (name -> value, null for an
// unidentified parameter), cost, rms, evaluations, seconds; and more: units, bounds,
// samples, iterations, termination, notes, stages (one object per method of a pipeline)
// and, where estimated, uncertainty (residual_variance, degrees_of_freedom, t_quantile,
// and per parameter standard_error, ci95 [lower, upper] or null, well_identified and the
// reason when it is not).
nlohmann::json FitToJson(const Fit& fit);

// Reads Stribeck parameters from an identify JSON object (its `params`) or from a plain
// object of name -> value. Every one of the eight names must be present and finite.
// Throws std::invalid_argument naming `source` and the missing or bad key.
StribeckParameters StribeckParametersFromJson(const nlohmann::json& json,
                                              const std::string& source);

// Reads and parses a JSON file; throws std::invalid_argument naming the file.
nlohmann::json ReadJsonFile(const std::string& path);

}  // namespace frictune
