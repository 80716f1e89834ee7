#pragma once

#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/friction/data_scale.h"
#include "frictune/friction/friction_model.h"
#include "frictune/friction/friction_sample.h"

namespace frictune {

// Measurements as a friction model reads them: one FrictionSample per row, in the rows'
// order, with the measured torque beside it.
struct ModelData {
  std::string source;
  std::vector<FrictionSample> samples;
  std::vector<double> torque;  // [N*m]
  bool has_time = false, has_position = false, has_temperature = false, has_load = false,
       has_acceleration = false;

  std::size_t size() const { return samples.size(); }
};

// The samples of `data` for `model`. The signals the model's effects need must be
// present: a missing one throws DataError naming the effect and the column. The inertia
// effect takes `acceleration`, or differentiates `speed` over `time`
// (data/differentiate.h); LuGre needs `time` increasing strictly. Signals no effect needs
// are copied when present and 0 otherwise.
ModelData PrepareModelData(const Measurements& data, const FrictionModel& model);
// What PrepareModelData checks of `data` for `model`, without building the samples: every
// column the effects need is present, and `time` increases where LuGre or a differentiated
// inertia needs it. Throws DataError as PrepareModelData does.
void CheckModelInputs(const Measurements& data, const FrictionModel& model);

// The sizes of the data that default bounds scale to (friction/data_scale.h), with the
// dominant period of the base model's residual in position when `position` is present
// (identify/position_period.h), and the least-squares estimate of the inertia when the
// log has an acceleration, recorded or differentiated from `time` as PrepareModelData
// does (identify/inertia_estimate.h).
DataScale ScaleOf(const Measurements& data);

// Names of the effects of the library whose columns `data` has, and, for the others,
// "effect: needs COLUMN" reasons.
struct ApplicableEffects {
  std::vector<Effect> effects;
  std::vector<std::string> skipped;  // one reason per effect that cannot be tried
};
ApplicableEffects EffectsApplicableTo(const Measurements& data);

}  // namespace frictune
