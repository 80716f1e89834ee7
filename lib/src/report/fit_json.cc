#include "frictune/report/fit_json.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

namespace frictune {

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
  };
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
