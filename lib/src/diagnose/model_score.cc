#include "frictune/diagnose/model_score.h"

#include <algorithm>
#include <cmath>

#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/separable_identifier.h"
#include "frictune/identify/uncertainty.h"

namespace frictune {

ModelScore ScoreModel(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                      const std::vector<double>* start, const CrossValidationFolds& folds) {
  IdentifyProblem problem;
  problem.data = &data;
  problem.model = model;
  problem.bounds = bounds;
  problem.start = start;
  ModelScore score;
  if (SeparableInapplicability(model).empty()) {
    score.fit = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(problem);
    score.method = "separable";
  } else {
    score.fit = CeresIdentifier(CeresIdentifier::Options{}).Identify(problem);
    score.method = start ? "ceres from the current fit" : "ceres";
  }
  score.fit.uncertainty = EstimateUncertainty(model, data, score.fit.params, bounds);
  score.residuals = ModelResiduals(model, score.fit.params, data);
  score.rms = score.fit.rms;
  const std::vector<bool> fitted = FittedParameters(score.fit.layout, data);
  score.parameters = static_cast<int>(std::count(fitted.begin(), fitted.end(), true));
  const double n = static_cast<double>(data.size());
  const double k = score.parameters;
  const double sse = std::max(2.0 * score.fit.cost, 1e-300);
  const double fit_term = n * std::log(sse / n);
  score.aicc = fit_term + 2.0 * k + (n - k - 1.0 > 0.0 ? 2.0 * k * (k + 1.0) / (n - k - 1.0) : INFINITY);
  score.bic = fit_term + k * std::log(n);
  score.held_out_rms = HeldOutRms(data, model, bounds, score.fit.params, folds);
  return score;
}

std::vector<double> SeededStart(const FrictionModel& model, const DataScale& scale,
                                const ParameterBounds& bounds, const Fit& from) {
  const ParameterLayout layout = model.Layout(scale);
  const std::vector<std::string> names = from.model.ParameterNames();
  std::vector<double> start(layout.size());
  for (int i = 0; i < layout.size(); ++i) {
    const ParameterSpec& spec = layout[i];
    const auto found = std::find(names.begin(), names.end(), spec.name);
    double value;
    if (found != names.end()) {
      value = from.params[found - names.begin()];
    } else if (std::isfinite(spec.initial)) {
      value = spec.initial;
    } else if (spec.scale == SearchScale::kLog) {
      value = std::sqrt(bounds.lower[i] * bounds.upper[i]);
    } else {
      value = 0.5 * (bounds.lower[i] + bounds.upper[i]);
    }
    start[i] = std::clamp(value, bounds.lower[i], bounds.upper[i]);
  }
  return start;
}

}  // namespace frictune
