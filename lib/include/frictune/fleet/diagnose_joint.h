#pragma once

#include "frictune/data/csv_reader.h"
#include "frictune/data/drive.h"
#include "frictune/diagnose/diagnosis.h"
#include "frictune/fleet/batch.h"
#include "frictune/friction/friction_model.h"

namespace frictune {

// The diagnose command as a JointAnalysis: each log read as `diagnose` reads it, `model`
// diagnosed on it (Diagnose: the fit, where it fails, the candidates and the verdict), the
// result as DiagnosisToJson with the reader's warnings among its notes. Its `base` is the
// fit of `model` (params and standard errors), which merge reads for the joint's
// parameters and drift, beside `missing_effect`. Set options.threads to 1 when the batch
// runs joints in parallel, where a diagnosis's own threads would only compete for the
// same cores.
JointAnalysis DiagnoseAnalysis(const Drive& drive, const CsvReadOptions& csv,
                               const FrictionModel& model, const DiagnoseOptions& options);

}  // namespace frictune
