#include "frictune/identify/pipeline.h"

#include <chrono>
#include <stdexcept>

#include "frictune/data/nearest_names.h"
#include "frictune/optimize/nlopt_minimizer.h"

namespace frictune {
namespace {

const std::string kNloptPrefix = "nlopt:";

std::unique_ptr<Identifier> MakeStage(const std::string& stage, const PipelineOptions& options) {
  if (stage == "ga") return std::make_unique<GeneticIdentifier>(options.ga, options.ga_scales);
  if (stage == "separable") return std::make_unique<SeparableIdentifier>(options.separable);
  if (stage == "ceres") return std::make_unique<CeresIdentifier>(options.ceres);
  if (stage.rfind(kNloptPrefix, 0) == 0) {
    NloptIdentifier::Options nlopt = options.nlopt;
    nlopt.algorithm = stage.substr(kNloptPrefix.size());
    return std::make_unique<NloptIdentifier>(nlopt);
  }
  const std::string suggestion = DidYouMean(stage, {"ga", "separable", "ceres"});
  throw std::invalid_argument("unknown method '" + stage + "' (" +
                              (suggestion.empty() ? "" : suggestion + " ") +
                              "expected ga, separable, ceres or nlopt:ALGORITHM, joined by "
                              "'+', e.g. ga+ceres)");
}

}  // namespace

IdentificationPipeline::IdentificationPipeline(const std::string& method,
                                               const PipelineOptions& options)
    : method_(method), uncertainty_(options.uncertainty) {
  std::size_t begin = 0;
  bool has_ceres = false;
  while (true) {
    const std::size_t end = method.find('+', begin);
    const std::string stage = method.substr(begin, end == std::string::npos ? end : end - begin);
    if (stage.empty()) {
      throw std::invalid_argument("method '" + method + "' has an empty stage");
    }
    const bool global = stage == "ga" || stage == "separable" ||
                        (stage.rfind(kNloptPrefix, 0) == 0 &&
                         NloptMinimizer::IsGlobal(stage.substr(kNloptPrefix.size())));
    if (!stages_.empty() && global) {
      throw std::invalid_argument("method '" + method + "': " + stage +
                                  " is global and takes no start point, so it can only be "
                                  "the first stage (e.g. " + stage + "+ceres)");
    }
    has_ceres = has_ceres || stage == "ceres";
    stage_names_.push_back(stage);
    stages_.push_back(MakeStage(stage, options));
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  if (options.ceres.loss != CeresIdentifier::Loss::kNone && !has_ceres) {
    throw std::invalid_argument("method '" + method + "' minimises plain least squares J_e; the " +
                                LossName(options.ceres.loss) +
                                " loss needs a ceres stage (e.g. separable+ceres)");
  }
}

Fit IdentificationPipeline::Identify(const Measurements& data, FrictionModel model,
                                     const DataScale& scale,
                                     const ParameterBounds& bounds) const {
  const auto started = std::chrono::steady_clock::now();
  model.AdaptTo(scale);
  for (const std::string& stage : stage_names_) {
    if (stage == "separable" && !SeparableInapplicability(model).empty()) {
      throw std::invalid_argument(SeparableInapplicability(model));
    }
  }
  const ModelData prepared = PrepareModelData(data, model);
  IdentifyProblem problem;
  problem.data = &prepared;
  problem.model = model;
  problem.bounds = bounds;
  Fit fit;
  for (const auto& stage : stages_) {
    Fit next = stage->Identify(problem);
    if (!fit.stages.empty()) {
      next.evaluations += fit.evaluations;
      next.iterations += fit.iterations;
      next.stages.insert(next.stages.begin(), fit.stages.begin(), fit.stages.end());
      next.notes.insert(next.notes.begin(), fit.notes.begin(), fit.notes.end());
      next.cost_history.insert(next.cost_history.begin(), fit.cost_history.begin(),
                               fit.cost_history.end());
    }
    fit = std::move(next);
    problem.start = &fit.params;
  }
  fit.method = method_;
  fit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (uncertainty_) fit.uncertainty = EstimateUncertainty(model, prepared, fit.params, bounds);
  return fit;
}

}  // namespace frictune
