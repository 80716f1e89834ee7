#pragma once

#include <cmath>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/identifier.h"
#include "test_support.h"

namespace frictune::testing {

// data/table2_n100.csv: global optimum J_e = 0.018188, local minimum 0.8012.
inline Measurements Table2Sweep() { return ReadMeasurementsCsv(Table2SweepPath(), Drive{}, nullptr); }

// The data with its default (data-scaled) search box and no start point.
inline IdentifyProblem DefaultProblem(const Measurements& data) {
  IdentifyProblem problem;
  problem.data = &data;
  problem.bounds = DefaultStribeckBounds(data);
  return problem;
}

inline double RelativeDifference(double value, double reference) {
  return std::abs(value - reference) / std::abs(reference);
}

// The rows of one sign only.
inline Measurements Branch(const Measurements& data, double sign) {
  Measurements branch;
  branch.source = data.source;
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data.speed[i] * sign > 0.0) {
      branch.speed.push_back(data.speed[i]);
      branch.torque.push_back(data.torque[i]);
    }
  }
  return branch;
}

}  // namespace frictune::testing
