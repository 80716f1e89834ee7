#pragma once

#include <nlohmann/json.hpp>

#include "frictune/identify/fit.h"

namespace frictune {

// The identify JSON object of the contract: method, model (the effects, empty for the
// base model), params (name -> value, effects' parameters included, null for an
// unidentified parameter), cost, rms, evaluations, seconds; and more: units, bounds,
// samples, iterations, termination, notes, stages (one object per method of a pipeline)
// and, where estimated, uncertainty (residual_variance, degrees_of_freedom, t_quantile,
// and per parameter standard_error, ci95 [lower, upper] or null, well_identified and the
// reason when it is not). friction/model_json.h reads the model and params back.
nlohmann::json FitToJson(const Fit& fit);

}  // namespace frictune
