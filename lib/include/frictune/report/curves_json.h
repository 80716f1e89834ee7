#pragma once

#include <nlohmann/json.hpp>

#include "frictune/data/measurements.h"
#include "frictune/diagnose/diagnosis.h"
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

// Adds to the diagnose object `json` of `diagnosis` (on `data`) what its report draws:
//   "measurements"     as MeasurementsJson,
//   "base"             + "model_torque" and "residuals" at every row,
//   "best"             {effect, rms, model_torque, residuals} of the missing effect's fit,
//                      null when nothing is missing,
//   "candidates"[i]    + "ic" (its BIC),
//   "failing_bins"     [{signal, from, to}]: per significant binned test, the range of the
//                      bin with the largest mean residual (speed ranges as |speed|, signal
//                      "speed" with the branch's sign).
void AddDiagnosisCurves(const Diagnosis& diagnosis, const Measurements& data,
                        nlohmann::json* json);

}  // namespace frictune
