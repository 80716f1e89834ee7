#include "frictune/fleet/drift.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "frictune/validation.h"

namespace frictune {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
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
  if (!fit.is_object() || !fit.contains("params") || !fit.at("params").is_object()) {
    throw std::invalid_argument(source + ": no 'params' object (expected an identify JSON)");
  }
  const nlohmann::json* errors = nullptr;
  if (fit.contains("uncertainty") && fit.at("uncertainty").is_object() &&
      fit.at("uncertainty").contains("parameters")) {
    errors = &fit.at("uncertainty").at("parameters");
  }
  ParameterEstimates estimates;
  for (const auto& [name, value] : fit.at("params").items()) {
    if (!value.is_null() && !value.is_number()) {
      throw std::invalid_argument(source + ": parameter '" + name + "' is " + value.dump() +
                                  ", not a number or null");
    }
    estimates.value[name] = value.is_number() ? value.get<double>() : kMissing;
    double standard_error = kMissing;
    if (errors && errors->contains(name) && errors->at(name).is_object() &&
        errors->at(name).contains("standard_error") &&
        errors->at(name).at("standard_error").is_number()) {
      standard_error = errors->at(name).at("standard_error").get<double>();
    }
    estimates.standard_error[name] = standard_error;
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
