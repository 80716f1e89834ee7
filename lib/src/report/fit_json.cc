#include "frictune/report/fit_json.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace frictune {
namespace {

// NaN (a value the method did not produce) as null.
nlohmann::json Number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json StagesToJson(const std::vector<FitStage>& stages) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& stage : stages) {
    list.push_back({{"method", stage.method},
                    {"termination", stage.termination},
                    {"message", stage.message},
                    {"iterations", stage.iterations},
                    {"evaluations", stage.evaluations},
                    {"seconds", stage.seconds},
                    {"objective", stage.objective},
                    {"initial_cost", Number(stage.initial_cost)},
                    {"final_cost", Number(stage.final_cost)}});
  }
  return list;
}

nlohmann::json UncertaintyToJson(const FitUncertainty& uncertainty) {
  nlohmann::json parameters = nlohmann::json::object();
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const ParameterUncertainty& u = uncertainty.parameters[i];
    nlohmann::json entry = {{"well_identified", u.well_identified},
                            {"standard_error", Number(u.standard_error)}};
    if (u.well_identified) {
      entry["ci95"] = {u.lower, u.upper};
    } else {
      entry["ci95"] = nullptr;
      entry["reason"] = u.reason;
    }
    parameters[StribeckParameters::Names()[i]] = entry;
  }
  return {{"residual_variance", uncertainty.residual_variance},
          {"degrees_of_freedom", uncertainty.degrees_of_freedom},
          {"t_quantile", uncertainty.t_quantile},
          {"parameters", parameters}};
}

}  // namespace

nlohmann::json FitToJson(const Fit& fit) {
  nlohmann::json params = nlohmann::json::object();
  nlohmann::json units = nlohmann::json::object();
  nlohmann::json bounds = nlohmann::json::object();
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const std::string& name = StribeckParameters::Names()[i];
    params[name] = fit.identified[i] ? nlohmann::json(fit.params[i]) : nlohmann::json(nullptr);
    units[name] = StribeckParameters::Units()[i];
    bounds[name] = {fit.bounds.lower[i], fit.bounds.upper[i]};
  }
  nlohmann::json json = {
      {"method", fit.method},      {"params", params},
      {"cost", fit.cost},          {"rms", fit.rms},
      {"evaluations", fit.evaluations}, {"seconds", fit.seconds},
      {"units", units},            {"bounds", bounds},
      {"samples", fit.samples},    {"iterations", fit.iterations},
      {"termination", fit.termination}, {"notes", fit.notes},
      {"stages", StagesToJson(fit.stages)},
  };
  if (fit.uncertainty) json["uncertainty"] = UncertaintyToJson(*fit.uncertainty);
  return json;
}

StribeckParameters StribeckParametersFromJson(const nlohmann::json& json,
                                              const std::string& source) {
  const nlohmann::json& params =
      json.is_object() && json.contains("params") ? json.at("params") : json;
  if (!params.is_object()) {
    throw std::invalid_argument(source + ": expected an object of Stribeck parameters");
  }
  StribeckParameters p;
  for (int i = 0; i < StribeckParameters::kSize; ++i) {
    const std::string& name = StribeckParameters::Names()[i];
    if (!params.contains(name)) {
      throw std::invalid_argument(source + ": missing parameter '" + name + "'");
    }
    const nlohmann::json& value = params.at(name);
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
      throw std::invalid_argument(source + ": parameter '" + name + "' is " + value.dump() +
                                  ", not a finite number");
    }
    p[i] = value.get<double>();
  }
  return p;
}

nlohmann::json ReadJsonFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::invalid_argument(path + ": cannot open file");
  try {
    return nlohmann::json::parse(file);
  } catch (const nlohmann::json::parse_error& error) {
    throw std::invalid_argument(path + ": not valid JSON (" + error.what() + ")");
  }
}

}  // namespace frictune
