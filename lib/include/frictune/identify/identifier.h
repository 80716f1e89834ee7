#pragma once

#include <string>
#include <vector>

#include "frictune/friction/friction_model.h"
#include "frictune/friction/parameter_layout.h"
#include "frictune/identify/fit.h"
#include "frictune/identify/model_data.h"

namespace frictune {

// What every identifier is given: the data prepared for the model, the model, its
// search box, and optionally a start point (the previous method's result in a pipeline
// such as ga+ceres).
struct IdentifyProblem {
  const ModelData* data = nullptr;
  FrictionModel model;
  ParameterBounds bounds;
  const std::vector<double>* start = nullptr;  // may be null
};

// One way of fitting a friction model. Methods never throw for a poor outcome: the
// Fit's termination says what happened. Bad input throws std::invalid_argument.
class Identifier {
 public:
  virtual ~Identifier() = default;
  virtual std::string Name() const = 0;
  virtual Fit Identify(const IdentifyProblem& problem) const = 0;
};

// Checks that the data can identify the base model and says which branches can be
// fitted. A branch with no rows is reported in `warnings` and left unidentified; a branch
// with rows but fewer distinct speeds than its four parameters throws DataError naming
// the source.
struct BranchCoverage {
  bool positive = false;
  bool negative = false;
};
BranchCoverage CheckIdentifiable(const Measurements& data, std::vector<std::string>* warnings);

// A Fit of `problem`'s model at `params`, with the layout, bounds, cost, RMS, sample count
// and identified flags (a parameter of a branch without rows is not identified).
Fit ScoredFit(const IdentifyProblem& problem, const std::string& method,
              std::vector<double> params);

// Appends `stage` to the fit's stages and takes the fit's evaluations, iterations, seconds
// and termination ("TERMINATION: message") from it: what one identifier reports.
void RecordStage(const FitStage& stage, Fit* fit);

// Which parameters a method varies: those of branches with data.
std::vector<bool> FittedParameters(const ParameterLayout& layout, const ModelData& data);

}  // namespace frictune
