#pragma once

#include <string>
#include <vector>

#include "frictune/identify/pipeline.h"

namespace frictune {

// Several identification methods run on the same data and box.
struct MethodComparison {
  std::vector<Fit> fits;  // in the order the methods were given
  std::size_t best = 0;   // index of the fit with the lowest J_e

  // How far J_e of fit i lies above the best one, relative: (J_e,i - J_e,best) / J_e,best.
  double ExcessOverBest(std::size_t i) const;
};

// ga, ga+ceres, ceres, nlopt:LN_BOBYQA, separable.
std::vector<std::string> DefaultComparisonMethods();

// A comma-separated list of method strings, e.g. "ga,separable,nlopt:LN_SBPLX". Throws
// std::invalid_argument for an empty list or an empty entry.
std::vector<std::string> ParseMethodList(const std::string& list);

// Builds every pipeline first (so a bad name fails before any run), then runs each.
MethodComparison CompareMethods(const Measurements& data, const FrictionModel& model,
                                const DataScale& scale, const ParameterBounds& bounds,
                                const std::vector<std::string>& methods,
                                const PipelineOptions& options);

}  // namespace frictune
