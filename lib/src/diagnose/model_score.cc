#include "frictune/diagnose/model_score.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "frictune/identify/ceres_identifier.h"
#include "frictune/identify/objective.h"
#include "frictune/identify/separable_identifier.h"
#include "frictune/identify/uncertainty.h"

namespace frictune {
namespace {

// Rows up to which the separable solver fits all of the data.
constexpr std::size_t kExactRows = 3000;

}  // namespace

ModelScore ScoreInSample(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                         const std::vector<double>* start) {
  IdentifyProblem problem;
  problem.data = &data;
  problem.model = model;
  problem.bounds = bounds;
  problem.start = start;
  ModelScore score;
  const bool separable = SeparableInapplicability(model).empty();
  const CeresIdentifier ceres(CeresIdentifier::Options{});
  if (separable && data.size() <= kExactRows) {
    score.fit = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(problem);
    score.method = "separable";
    if (start) {
      // From the current fit the new effect only has to grow from its neutral value. With
      // several non-linear parameters (a ripple period beside the two Stribeck speeds) the
      // separable solver searches a coarse grid and may stop in another basin, so Ceres
      // from the current fit checks it and the lower J_e is kept.
      Fit local = ceres.Identify(problem);
      if (local.cost < score.fit.cost) {
        score.fit = std::move(local);
        score.method = "ceres from the current fit (below separable)";
      }
    }
  } else if (separable) {
    // The separable solver evaluates the model once per linear parameter and row at every
    // profile point: on a long log it runs on every k-th row, and Ceres refines on all rows
    // from whichever start, that or the current fit, has the lower J_e.
    const std::size_t stride = (data.size() + kExactRows - 1) / kExactRows;
    ModelData subsample = data;
    subsample.samples.clear();
    subsample.torque.clear();
    for (std::size_t i = 0; i < data.size(); i += stride) {
      subsample.samples.push_back(data.samples[i]);
      subsample.torque.push_back(data.torque[i]);
    }
    IdentifyProblem coarse = problem;
    coarse.data = &subsample;
    const std::vector<double> global = SeparableIdentifier(SeparableIdentifier::Options{}).Identify(coarse).params;
    const ModelObjective objective(model, data);
    const bool from_global = !start || objective.Cost(global.data()) < objective.Cost(start->data());
    problem.start = from_global ? &global : start;
    score.fit = ceres.Identify(problem);
    score.method = from_global ? "separable on one row in " + std::to_string(stride) +
                                     ", then ceres"
                               : "ceres from the current fit";
  } else {
    score.fit = ceres.Identify(problem);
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
  return score;
}

ModelScore ScoreModel(const ModelData& data, const FrictionModel& model, const ParameterBounds& bounds,
                      const std::vector<double>* start, const CrossValidationFolds& folds) {
  ModelScore score = ScoreInSample(data, model, bounds, start);
  score.held_out_rms = HeldOutRms(data, model, bounds, score.fit.params, folds);
  return score;
}

std::vector<double> SeededStart(const FrictionModel& model, const DataScale& scale,
                                const ParameterBounds& bounds, const Fit& from, const Fit* also) {
  const ParameterLayout layout = model.Layout(scale);
  // The value of the parameter `name` in `fit`, if it has one.
  const auto value_in = [](const Fit* fit, const std::string& name) -> std::optional<double> {
    if (!fit) return std::nullopt;
    const std::vector<std::string> names = fit->model.ParameterNames();
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end()) return std::nullopt;
    return fit->params[found - names.begin()];
  };
  std::vector<double> start(layout.size());
  for (int i = 0; i < layout.size(); ++i) {
    const ParameterSpec& spec = layout[i];
    double value;
    if (const std::optional<double> fitted = value_in(&from, spec.name)) {
      value = *fitted;
    } else if (const std::optional<double> other = value_in(also, spec.name)) {
      value = *other;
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
