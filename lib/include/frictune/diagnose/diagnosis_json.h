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

// The steps of DiagnoseUntilComplete (at least one): the first step's diagnosis, as
// DiagnosisToJson writes it (so `base`, `candidates` and `missing_effect` are those of the
// model diagnosed first), with the loop summed up beside it: "steps" [every step's
// diagnosis], "missing_effects" (the effects found, in order), "model" (the final effect
// names) and "remaining_structure" (of the last step).
nlohmann::json DiagnosisStepsToJson(const std::vector<Diagnosis>& steps);

}  // namespace frictune
