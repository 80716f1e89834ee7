#include "frictune/fleet/identify_joint.h"

#include "frictune/data/csv_reader.h"
#include "frictune/identify/identifier.h"
#include "frictune/report/fit_json.h"

namespace frictune {

IdentifyInput PrepareIdentifyInput(const std::string& text, const std::string& source,
                                   const Drive& drive,
                                   const std::vector<std::string>& bound_assignments) {
  IdentifyInput input;
  input.data = ParseMeasurementsCsv(text, source, drive, &input.warnings);
  CheckIdentifiable(input.data, &input.warnings);
  input.bounds = DefaultStribeckBounds(input.data);
  for (const auto& assignment : bound_assignments) input.bounds.Apply(assignment);
  input.bounds.Validate();
  return input;
}

JointAnalysis IdentifyAnalysis(const IdentificationPipeline& pipeline, const Drive& drive,
                               const std::vector<std::string>& bound_assignments) {
  return [&pipeline, drive, bound_assignments](const std::string& text, const std::string& source) {
    const IdentifyInput input = PrepareIdentifyInput(text, source, drive, bound_assignments);
    Fit fit = pipeline.Identify(input.data, input.bounds);
    fit.notes.insert(fit.notes.end(), input.warnings.begin(), input.warnings.end());
    return FitToJson(fit);
  };
}

}  // namespace frictune
