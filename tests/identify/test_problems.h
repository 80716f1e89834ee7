#pragma once

#include <cmath>
#include <vector>

#include "frictune/data/csv_reader.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/identifier.h"
#include "frictune/identify/model_data.h"
#include "test_support.h"

namespace frictune::testing {

// data/table2_n100.csv: global optimum J_e = 0.018188, local minimum 0.8012.
inline Measurements Table2Sweep() { return ReadMeasurementsCsv(Table2SweepPath(), Drive{}, nullptr); }

// An identification problem that owns its prepared data: the model (the base model by
// default) with its default, data-scaled box and no start point.
class OwnedProblem {
 public:
  explicit OwnedProblem(const Measurements& data, FrictionModel model = {})
      : data_(PrepareModelData(data, model)) {
    const DataScale scale = ScaleOf(data);
    model.AdaptTo(scale);
    problem_.model = model;
    problem_.data = &data_;
    problem_.bounds = DefaultBounds(model, scale);
  }
  OwnedProblem(const OwnedProblem&) = delete;
  OwnedProblem& operator=(const OwnedProblem&) = delete;

  operator const IdentifyProblem&() const { return problem_; }
  IdentifyProblem& operator*() { return problem_; }
  IdentifyProblem* operator->() { return &problem_; }
  const ModelData& data() const { return data_; }

 private:
  ModelData data_;
  IdentifyProblem problem_;
};

// The data's problem for the base model; usable wherever an IdentifyProblem is.
inline OwnedProblem DefaultProblem(const Measurements& data) { return OwnedProblem(data); }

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

inline std::vector<double> Table2Vector() {
  const StribeckParameters p = StribeckParameters::PaperTable2();
  return {p.values.begin(), p.values.end()};
}

}  // namespace frictune::testing
