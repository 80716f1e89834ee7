#pragma once

#include <string>
#include <vector>

#include "frictune/data/drive.h"
#include "frictune/data/measurements.h"
#include "frictune/fleet/batch.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/pipeline.h"

namespace frictune {

// A log made ready for identification: the measurements, the search box from the
// defaults and the NAME=LOWER:UPPER assignments, and the reader's warnings.
struct IdentifyInput {
  Measurements data;
  StribeckBounds bounds;
  std::vector<std::string> warnings;
};

// Parses the log `text` (from `source`) through `drive` and builds its search box.
// Throws DataError for the log, std::invalid_argument for a bad bound.
IdentifyInput PrepareIdentifyInput(const std::string& text, const std::string& source,
                                   const Drive& drive,
                                   const std::vector<std::string>& bound_assignments);

// The identify command as a JointAnalysis: each log through `pipeline` (which must
// outlive the analysis), the result as FitToJson with the reader's warnings among its
// notes. The pipeline is shared by every thread; build it with the GA's own threads at 1
// and no progress callback when the batch runs joints in parallel.
JointAnalysis IdentifyAnalysis(const IdentificationPipeline& pipeline, const Drive& drive,
                               const std::vector<std::string>& bound_assignments);

}  // namespace frictune
