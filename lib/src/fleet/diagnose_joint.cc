#include "frictune/fleet/diagnose_joint.h"

#include <string>
#include <vector>

#include "frictune/diagnose/diagnosis_json.h"

namespace frictune {

JointAnalysis DiagnoseAnalysis(const Drive& drive, const CsvReadOptions& csv,
                               const FrictionModel& model, const DiagnoseOptions& options) {
  options.Validate();
  return [drive, csv, model, options](const std::string& text, const std::string& source) {
    std::vector<std::string> warnings;
    const Measurements data = ParseMeasurementsCsv(text, source, drive, &warnings, csv);
    nlohmann::json json = DiagnosisToJson(Diagnose(data, model, options));
    for (const std::string& warning : warnings) json["notes"].push_back(warning);
    return json;
  };
}

}  // namespace frictune
