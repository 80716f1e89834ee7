#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "frictune/diagnose/diagnosis.h"

namespace frictune {

// The diagnosis as JSON, keys documented in docs/diagnosis.md ("JSON"): `base` (the
// model diagnosed: rms, held_out_rms, aicc, bic, params), `structure` (every test, with
// binned residual means to plot), `candidates` (best first: effect, rms, held_out_rms,
// aicc, bic, parameters with intervals, verdict), `missing_effect` (a name or null),
// `indistinguishable`, `skipped`, `after`, `remaining_structure`, `remaining`,
// `unexplained`, `notes`.
nlohmann::json DiagnosisToJson(const Diagnosis& diagnosis);

// The steps of DiagnoseUntilComplete: {"steps": [...], "model": final effect names,
// "missing_effects": the effects found in order, "remaining_structure": of the last step}.
nlohmann::json DiagnosisStepsToJson(const std::vector<Diagnosis>& steps);

}  // namespace frictune
