#pragma once

#include <memory>
#include <string>
#include <vector>

#include "frictune/identify/bounds.h"
#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/genetic_identifier.h"
#include "frictune/identify/nlopt_identifier.h"
#include "frictune/identify/separable_identifier.h"

namespace frictune {

// The settings of every method a pipeline may contain.
struct PipelineOptions {
  GeneticAlgorithm::Options ga;
  GeneticIdentifier::SearchScales ga_scales =
      GeneticIdentifier::SearchScales::kLayout;
  CeresIdentifier::Options ceres;
  NloptIdentifier::Options nlopt;
  SeparableIdentifier::Options separable;
  bool uncertainty = true;  // estimate the uncertainty of the final fit
};

// A chain of identifiers from a method string: stages joined by '+', each one of
//   ga | separable | ceres | nlopt:ALGORITHM
// e.g. "ga+ceres" or "ga+nlopt:LD_LBFGS". Every stage after the first starts from the
// previous stage's result. ga and separable are global and take no start point, so they
// may only come first.
//
// The usual call, with the default box scaled to the data:
//   const DataScale scale = ScaleOf(data);
//   pipeline.Identify(data, model, scale, DefaultBounds(model, scale));
class IdentificationPipeline {
 public:
  // Throws std::invalid_argument for an unknown stage, an unknown NLopt algorithm, a
  // global method after the first stage, or a robust loss in a pipeline without ceres.
  IdentificationPipeline(const std::string& method, const PipelineOptions& options);

  const std::string& method() const { return method_; }
  // Fits `model` to `data` inside `bounds`, running the stages in order. The model is
  // first adapted to the data (FrictionModel::AdaptTo) and its columns checked
  // (PrepareModelData throws DataError naming a missing column). The Fit's evaluations
  // and iterations add up over the stages, its seconds are the wall time of all stages
  // (not of the uncertainty estimate that follows), its stages list each one, and its
  // uncertainty is at the final point. Throws std::invalid_argument when a stage does not
  // apply to the model (separable on lugre), naming the method to use instead.
  Fit Identify(const Measurements& data, FrictionModel model, const DataScale& scale,
               const ParameterBounds& bounds) const;

 private:
  std::string method_;
  std::vector<std::unique_ptr<Identifier>> stages_;
  std::vector<std::string> stage_names_;
  bool uncertainty_;
};

}  // namespace frictune
