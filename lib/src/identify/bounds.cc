#include "frictune/identify/bounds.h"


namespace frictune {

ParameterBounds DefaultBounds(const FrictionModel& model, const DataScale& scale,
                              const std::vector<std::string>& assignments) {
  const ParameterLayout layout = model.Layout(scale);
  ParameterBounds bounds = layout.DefaultBounds();
  for (const std::string& assignment : assignments) layout.ApplyBound(assignment, &bounds);
  layout.Validate(bounds);
  return bounds;
}

}  // namespace frictune
