#include "frictune/identify/bounds.h"

#include <stdexcept>

namespace frictune {

ParameterBounds DefaultBounds(const FrictionModel& model, const DataScale& scale,
                              const std::vector<std::string>& assignments) {
  const ParameterLayout layout = model.Layout(scale);
  ParameterBounds bounds = layout.DefaultBounds();
  layout.Validate(bounds);
  ApplyBoundAssignments(layout, assignments, &bounds);
  return bounds;
}

void ApplyBoundAssignments(const ParameterLayout& layout,
                           const std::vector<std::string>& assignments, ParameterBounds* bounds) {
  for (const std::string& assignment : assignments) {
    layout.ApplyBound(assignment, bounds);
    try {
      layout.Validate(*bounds);
    } catch (const std::invalid_argument& error) {
      throw std::invalid_argument("'" + assignment + "': " + error.what());
    }
  }
}

}  // namespace frictune
