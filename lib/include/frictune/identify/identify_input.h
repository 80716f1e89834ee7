#pragma once

#include <string>
#include <vector>

#include "frictune/data/csv_reader.h"
#include "frictune/data/drive.h"
#include "frictune/data/measurements.h"
#include "frictune/friction/data_scale.h"
#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"

namespace frictune {

// A log made ready for identification, as `identify` and a fleet's `batch` read it: the
// measurements, the model (the base model and `effects`, adapted to the data), the data's
// scale, the default search box, and the reader's warnings (a branch without rows, an
// effect parameter the data cannot determine).
struct IdentifyInput {
  Measurements data;
  FrictionModel model;
  DataScale scale;
  ParameterBounds bounds;  // the model's default box; --bound assignments are the caller's
  std::vector<std::string> warnings;
};

// Parses the log `text` (from `source`) through `drive`. Throws DataError for the log,
// including a column an effect needs and the data lack.
IdentifyInput PrepareIdentifyInput(const std::string& text, const std::string& source,
                                   const Drive& drive, const CsvReadOptions& csv,
                                   const std::vector<Effect>& effects);

}  // namespace frictune
