#include "frictune/identify/identify_input.h"

#include <algorithm>

#include "frictune/identify/identifier.h"
#include "frictune/identify/model_data.h"

namespace frictune {

IdentifyInput PrepareIdentifyInput(const std::string& text, const std::string& source,
                                   const Drive& drive, const CsvReadOptions& csv,
                                   const std::vector<Effect>& effects) {
  IdentifyInput input;
  input.data = ParseMeasurementsCsv(text, source, drive, &input.warnings, csv);
  CheckIdentifiable(input.data, &input.warnings);
  input.model = FrictionModel(effects);
  CheckModelInputs(input.data, input.model);  // a missing column is an error here
  input.scale = ScaleOf(input.data);
  input.model.AdaptTo(input.scale);
  const ParameterLayout layout = input.model.Layout(input.scale);
  for (const ParameterSpec& spec : layout.specs()) {
    const std::string& signal = spec.needs_variation_of;
    const auto found = input.data.signals.find(signal);
    if (signal.empty() || found == input.data.signals.end()) continue;
    const auto [low, high] = std::minmax_element(found->second.begin(), found->second.end());
    if (*low == *high) {
      input.warnings.push_back(input.data.source + ": the data hold one " + signal + " (" +
                               std::to_string(*low) + "), so " + spec.name +
                               " cannot be determined; it is flagged in the fit");
    }
  }
  input.bounds = layout.DefaultBounds();
  layout.Validate(input.bounds);
  return input;
}

}  // namespace frictune
