#pragma once

#include <nlohmann/json.hpp>

#include "frictune/data/measurements.h"
#include "frictune/identify/fit.h"

namespace frictune {

// What a report draws beside the identify and compare JSON of the contract.

// The measured rows: {"speed": [...], "torque": [...], SIGNAL: [...] for every other
// signal, "mean_abs_torque"}, in row order, SI units.
nlohmann::json MeasurementsJson(const Measurements& data);

// Adds to the identify object `fit_json` of `fit` (fitted to `data`):
//   "parameter_names"  the parameters in the layout's order (a JSON object is unordered),
//   "cost_history"     best J_e after each generation or iteration, where recorded,
//   "curves"           {"residual": [...]} (eq. 28, the whole model) at every row, and the
//                      model on a speed grid spanning each branch's data (without the
//                      terms that do not depend on speed: a ripple, the inertia term; at
//                      the data's mean temperature and payload),
//                      "positive"/"negative": {"speed": [...], "torque": [...]} (empty
//                      for a branch without data).
void AddFitCurves(const Fit& fit, const Measurements& data, nlohmann::json* fit_json);

}  // namespace frictune
