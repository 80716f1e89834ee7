#include "frictune/identify/comparison.h"

#include <stdexcept>

namespace frictune {

double MethodComparison::ExcessOverBest(std::size_t i) const {
  const double best_cost = fits.at(best).cost;
  return (fits.at(i).cost - best_cost) / best_cost;
}

std::vector<std::string> DefaultComparisonMethods() {
  return {"ga", "ga+ceres", "ceres", "nlopt:LN_BOBYQA", "separable"};
}

std::vector<std::string> ParseMethodList(const std::string& list) {
  std::vector<std::string> methods;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = list.find(',', begin);
    methods.push_back(list.substr(begin, end == std::string::npos ? end : end - begin));
    if (methods.back().empty()) {
      throw std::invalid_argument("method list '" + list +
                                  "' has an empty entry (expected e.g. ga,ga+ceres,separable)");
    }
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return methods;
}

MethodComparison CompareMethods(const Measurements& data, const FrictionModel& model,
                                const DataScale& scale, const ParameterBounds& bounds,
                                const std::vector<std::string>& methods,
                                const PipelineOptions& options) {
  if (methods.empty()) throw std::invalid_argument("no methods to compare");
  std::vector<IdentificationPipeline> pipelines;
  for (const auto& method : methods) pipelines.emplace_back(method, options);
  MethodComparison comparison;
  for (const auto& pipeline : pipelines) {
    comparison.fits.push_back(pipeline.Identify(data, model, scale, bounds));
    if (comparison.fits.back().cost < comparison.fits[comparison.best].cost) {
      comparison.best = comparison.fits.size() - 1;
    }
  }
  return comparison;
}

}  // namespace frictune
