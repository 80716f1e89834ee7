#pragma once

#include <string>
#include <vector>

#include "frictune/data/measurements.h"
#include "frictune/identify/bounds.h"
#include "frictune/identify/fit.h"

namespace frictune {

// What every identifier is given: the measurements, the search box, and optionally a
// start point (the previous method's result in a pipeline such as ga+ceres).
struct IdentifyProblem {
  const Measurements* data = nullptr;
  StribeckBounds bounds;
  const StribeckParameters* start = nullptr;  // may be null
};

// One way of fitting the Stribeck model. Methods never throw for a poor outcome: the
// Fit's termination says what happened. Bad input throws std::invalid_argument.
class Identifier {
 public:
  virtual ~Identifier() = default;
  virtual std::string Name() const = 0;
  virtual Fit Identify(const IdentifyProblem& problem) const = 0;
};

// Checks that the data can identify the model and says which branches can be fitted.
// A branch with no rows is reported in `warnings` and left unidentified; a branch with
// rows but fewer than its four parameters throws DataError naming the source.
struct BranchCoverage {
  bool positive = false;
  bool negative = false;
};
BranchCoverage CheckIdentifiable(const Measurements& data, std::vector<std::string>* warnings);

// Fills the cost, RMS, sample count and identified flags of `fit` from its parameters.
void ScoreFit(const Measurements& data, Fit* fit);

// Appends `stage` to the fit's stages and takes the fit's evaluations, iterations, seconds
// and termination ("TERMINATION: message") from it: what one identifier reports.
void RecordStage(const FitStage& stage, Fit* fit);

}  // namespace frictune
