#pragma once

#include <string>
#include <vector>

#include "frictune/data/csv_reader.h"
#include "frictune/data/drive.h"
#include "frictune/fleet/batch.h"
#include "frictune/friction/effect.h"
#include "frictune/identify/pipeline.h"

namespace frictune {

// The identify command as a JointAnalysis: each log read as `identify` reads it
// (identify/identify_input.h, the model with `effects`, the box with `bound_assignments`),
// fitted by `pipeline` (which must outlive the analysis), the result as FitToJson with the
// reader's warnings among its notes. The pipeline is shared by every thread; build it with
// the GA's own threads at 1 and no progress callback when the batch runs joints in
// parallel.
JointAnalysis IdentifyAnalysis(const IdentificationPipeline& pipeline, const Drive& drive,
                               const CsvReadOptions& csv, const std::vector<Effect>& effects,
                               const std::vector<std::string>& bound_assignments);

}  // namespace frictune
