#include "frictune/fleet/drift.h"

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

// The standard errors a fit JSON gives, by parameter name: identify's under
// `uncertainty.parameters.NAME`, a diagnosed model's (diagnose's `base`) in its
// `parameters` list.
std::map<std::string, double> StandardErrorsOf(const nlohmann::json& fit) {
  std::map<std::string, double> errors;
  auto read = [&errors](const std::string& name, const nlohmann::json& entry) {
    if (entry.is_object() && entry.contains("standard_error") &&
        entry.at("standard_error").is_number()) {
      errors[name] = entry.at("standard_error").get<double>();
    }
  };
  if (fit.contains("uncertainty") && fit.at("uncertainty").is_object() &&
      fit.at("uncertainty").contains("parameters") &&
      fit.at("uncertainty").at("parameters").is_object()) {
    for (const auto& [name, entry] : fit.at("uncertainty").at("parameters").items()) read(name, entry);
  } else if (fit.contains("parameters") && fit.at("parameters").is_array()) {
    for (const nlohmann::json& entry : fit.at("parameters")) {
      if (entry.is_object() && entry.contains("name") && entry.at("name").is_string()) {
        read(entry.at("name").get<std::string>(), entry);
      }
    }
  }
  return errors;
}

}  // namespace

void DriftOptions::Validate() const {
  RequireAtLeast("drift z threshold", z_threshold, 0.0);
  RequireAtLeast("drift relative threshold", relative_threshold, 0.0);
}

ParameterEstimates EstimatesFromFitJson(const nlohmann::json& json, const std::string& source) {
  const nlohmann::json& fit =
      json.is_object() && json.contains("result") && json.at("result").is_object()
          ? json.at("result")
          : json;
  // A batch record of a joint whose analysis failed holds its error and no fit.
  if (json.is_object() && json.contains("result") && json.at("result").is_null() &&
      json.contains("error") && json.at("error").is_string()) {
    throw std::invalid_argument(source + ": a record whose analysis failed, so it has no fit "
                                "to compare with (" + json.at("error").get<std::string>() + ")");
  }
  if (!fit.is_object() || !fit.contains("params") || !fit.at("params").is_object()) {
    throw std::invalid_argument(source + ": no 'params' object (expected an identify JSON)");
  }
  const std::map<std::string, double> errors = StandardErrorsOf(fit);
  ParameterEstimates estimates;
  for (const auto& [name, value] : fit.at("params").items()) {
    if (!value.is_null() && !value.is_number()) {
      throw std::invalid_argument(source + ": parameter '" + name + "' is " + value.dump() +
                                  ", not a number or null");
    }
    estimates.value[name] = value.is_number() ? value.get<double>() : kMissing;
    const auto error = errors.find(name);
    estimates.standard_error[name] = error != errors.end() ? error->second : kMissing;
  }
  return estimates;
}

nlohmann::json EstimatesToJson(const ParameterEstimates& estimates) {
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json errors = nlohmann::json::object();
  for (const auto& [name, value] : estimates.value) params[name] = Number(value);
  for (const auto& [name, value] : estimates.standard_error) {
    errors[name] = {{"standard_error", Number(value)}};
  }
  return {{"params", params}, {"uncertainty", {{"parameters", errors}}}};
}

std::map<std::string, ParameterDrift> ComputeDrift(const ParameterEstimates& current,
                                                   const ParameterEstimates& reference,
                                                   const DriftOptions& options) {
  options.Validate();
  std::map<std::string, ParameterDrift> drift;
  for (const auto& [name, value] : current.value) {
    const auto before = reference.value.find(name);
    if (before == reference.value.end() || !std::isfinite(value) ||
        !std::isfinite(before->second)) {
      continue;
    }
    ParameterDrift d;
    d.reference = before->second;
    d.value = value;
    d.change = value - d.reference;
    d.relative = d.reference != 0.0 ? d.change / std::abs(d.reference)
                 : d.change == 0.0
                     ? 0.0
                     : std::copysign(std::numeric_limits<double>::infinity(), d.change);
    const double se_now =
        current.standard_error.count(name) ? current.standard_error.at(name) : kMissing;
    const double se_before =
        reference.standard_error.count(name) ? reference.standard_error.at(name) : kMissing;
    const double combined = std::hypot(se_now, se_before);
    d.z = std::isfinite(combined) && combined > 0.0 ? d.change / combined : kMissing;
    d.flagged = std::isfinite(d.z) && std::abs(d.z) >= options.z_threshold &&
                std::abs(d.relative) >= options.relative_threshold;
    drift[name] = d;
  }
  return drift;
}

}  // namespace frictune
