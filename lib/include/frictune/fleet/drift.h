#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace frictune {

// When a parameter's change against the joint's reference counts as drift.
struct DriftOptions {
  // |z| at or above which a change is significant: 3 keeps the chance that pure noise
  // flags one given parameter near 0.3 % (two-sided normal tail).
  double z_threshold = 3.0;
  // |change| / |reference value| at or above which a change matters in practice: a
  // joint whose Coulomb friction rose 10 % is worth a look, one that rose 1 % is not.
  double relative_threshold = 0.10;

  // Throws std::invalid_argument naming a threshold that is negative or not finite.
  void Validate() const;
};

// A fit reduced to what drift needs, by parameter name: values and standard errors
// (NaN where the fit has no standard error or the value is null).
struct ParameterEstimates {
  std::map<std::string, double> value;
  std::map<std::string, double> standard_error;
};

// Reads `params` (name -> value) and `uncertainty.parameters.NAME.standard_error` of a
// fit JSON; a fleet record (whose fit is under `result`) is read through its result.
// Throws std::invalid_argument naming `source` when there is no `params` object or a
// value is neither a number nor null.
ParameterEstimates EstimatesFromFitJson(const nlohmann::json& fit, const std::string& source);
// The estimates as the smallest fit JSON that EstimatesFromFitJson reads back.
nlohmann::json EstimatesToJson(const ParameterEstimates& estimates);

// One parameter's drift from `reference` to `value`.
struct ParameterDrift {
  double reference = 0.0;
  double value = 0.0;
  double change = 0.0;    // value - reference, in the parameter's unit
  double relative = 0.0;  // change / |reference|; +-inf for a reference of 0
  // change / sqrt(se_value^2 + se_reference^2): the change in units of its standard error
  // when the two fits' errors are independent. NaN when either standard error is missing.
  double z = 0.0;
  bool flagged = false;  // |z| >= z_threshold and |relative| >= relative_threshold
};

// Drift of every parameter that both fits have a value for, by name. A parameter
// without standard errors is never flagged: its change cannot be told from noise.
// Validates `options`.
std::map<std::string, ParameterDrift> ComputeDrift(const ParameterEstimates& current,
                                                   const ParameterEstimates& reference,
                                                   const DriftOptions& options);

}  // namespace frictune
