// The 100-sample Table 2 sweep (data/table2_n100.csv) that the identification benchmarks
// time their methods on, read once per program.
#pragma once

#include <string>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/model_data.h"

namespace frictune {

inline const Measurements& Table2Sweep() {
  static const Measurements data = ReadMeasurementsCsv(
      std::string(FRICTUNE_SOURCE_DIR) + "/data/table2_n100.csv", Drive{}, nullptr);
  return data;
}

// The sweep prepared for the base model's cost.
inline const ModelData& Table2Data() {
  static const ModelData data = PrepareModelData(Table2Sweep(), FrictionModel());
  return data;
}

}  // namespace frictune
