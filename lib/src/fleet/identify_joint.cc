#include "frictune/fleet/identify_joint.h"

#include "frictune/identify/bounds.h"
#include "frictune/identify/identify_input.h"
#include "frictune/report/fit_json.h"

namespace frictune {

JointAnalysis IdentifyAnalysis(const IdentificationPipeline& pipeline, const Drive& drive,
                               const CsvReadOptions& csv, const std::vector<Effect>& effects,
                               const std::vector<std::string>& bound_assignments) {
  return [&pipeline, drive, csv, effects, bound_assignments](const std::string& text,
                                                             const std::string& source) {
    IdentifyInput input = PrepareIdentifyInput(text, source, drive, csv, effects);
    ApplyBoundAssignments(input.model.Layout(input.scale), bound_assignments, &input.bounds);
    Fit fit = pipeline.Identify(input.data, input.model, input.scale, input.bounds);
    fit.notes.insert(fit.notes.end(), input.warnings.begin(), input.warnings.end());
    return FitToJson(fit);
  };
}

}  // namespace frictune
